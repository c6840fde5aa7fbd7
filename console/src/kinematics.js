// Kinematics of the pantograph arm: the same model as motion/arm.py (Arm.linkage_points,
// Arm.forward, Arm.inverse, Arm.brick_tool_pose), here to draw the arm in the browser.
// Arm base frame: origin on the theta1 axis at the deck, z up; joints
// q = [theta1, d2, d3, theta4, theta5] [rad, m, m, rad, rad]. Lengths in metres.
// `arm` is the `arm` object of GET /v1/robot: {l, L, pivot_r, pivot_z, wrist_d, tool_offset, joints}.

const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const mul = (k, a) => [k * a[0], k * a[1], k * a[2]];

/** Points O, C, D, E, F, G, H, P [m] and the tool frame axes n, s, a of joints q, in the arm base frame. */
export function armPoints(arm, q) {
  const [t1, d2, d3, t4, t5] = q;
  const { l, L, pivot_r: pr, pivot_z: pz, wrist_d: d } = arm;
  const [g, ts, ta] = arm.tool_offset;
  const c = Math.hypot(d2, d3);
  const a1 = Math.acos(Math.min(c / (2 * l), 1)), a2 = Math.atan2(d2, d3);
  const c1 = Math.cos(t1), s1 = Math.sin(t1);
  const u = [c1, s1, 0], z = [0, 0, 1], w = [-s1, c1, 0];
  const plane = (r, ang) => add(mul(r * Math.cos(ang), u), mul(r * Math.sin(ang), z));
  const O = add(mul(pr, u), mul(pz, z));
  const D = add(O, plane(l, a2 + a1));
  const C = add(D, plane(l, a2 - a1));
  const E = add(O, plane(l + L, a2 + a1));
  const F = add(E, plane(l, a2 - a1));
  const G = add(E, plane(l + L, a2 - a1));
  const beta = 0.5 * Math.PI - a1 + a2 + t4;
  const cb = Math.cos(beta), sb = Math.sin(beta), c5 = Math.cos(t5), s5 = Math.sin(t5);
  const n = add(mul(sb, u), mul(cb, z));
  const m = add(mul(cb, u), mul(-sb, z));
  const s = add(mul(-c5, w), mul(s5, m));
  const a = add(mul(s5, w), mul(c5, m));
  const H = add(G, mul(d, n));
  const P = add(add(H, mul(g, n)), add(mul(ts, s), mul(ta, a)));
  return { O, C, D, E, F, G, H, P, n, s, a };
}

/** Tool frame (n, s, a, p) holding a brick centred at (x, y, z), yaw [rad], gripper vertical (Arm.brick_tool_pose). */
export function brickToolPose(x, y, z, yaw) {
  const cy = Math.cos(yaw), sy = Math.sin(yaw);
  return { n: [0, 0, -1], s: [sy, -cy, 0], a: [-cy, -sy, 0], p: [x, y, z] };
}

/** Closed-form inverse (Arm.inverse): tool frame {n, s, a, p} -> q, or null when out of reach or limits. */
export function armInverse(arm, T) {
  const { l, L, pivot_r: pr, pivot_z: pz, wrist_d: d } = arm;
  const [g, ts, ta] = arm.tool_offset;
  const { n, s, a, p } = T;
  const e = d + g, k = (L + l) / l;
  const gx = p[0] - e * n[0] - ts * s[0] - ta * a[0];
  const gy = p[1] - e * n[1] - ts * s[1] - ta * a[1];
  const gz = p[2] - e * n[2] - ts * s[2] - ta * a[2];
  const r = Math.hypot(gx, gy);
  if (r < 1e-3) return null;
  const c1 = gx / r, s1 = gy / r;
  if (Math.abs(-s1 * n[0] + c1 * n[1]) > 1e-6) return null;
  const d3 = (r - pr) / k, d2 = (gz - pz) / k, c = Math.hypot(d2, d3);
  if (c >= 2 * l - 1e-3 || c < 1e-3) return null;
  const beta = Math.atan2(c1 * n[0] + s1 * n[1], n[2]);
  const lim = arm.joints.map((j) => [j.min, j.max]);
  const TWO_PI = 2 * Math.PI;
  let t4 = beta - 0.5 * Math.PI + Math.acos(c / (2 * l)) - Math.atan2(d2, d3);
  t4 = lim[3][0] + (((t4 - lim[3][0]) % TWO_PI) + TWO_PI) % TWO_PI;
  if (t4 > lim[3][1] + 1e-9 && t4 - TWO_PI >= lim[3][0] - 1e-9) t4 -= TWO_PI;
  const t5 = Math.atan2(c1 * a[1] - s1 * a[0], s1 * s[0] - c1 * s[1]);
  const q = [Math.atan2(gy, gx), d2, d3, t4, t5];
  for (let i = 0; i < 5; i++) if (q[i] < lim[i][0] - 1e-9 || q[i] > lim[i][1] + 1e-9) return null;
  return q;
}

/** The arm base frame in the site frame for a platform pose (x, y, yaw [rad], lift [m]): {x, y, z, yaw}. */
export function armBaseInSite(platform, pose) {
  const [bx, by, bz, byaw] = platform.arm_base;
  const [x, y, yaw, lift = 0] = pose;
  const c = Math.cos(yaw), s = Math.sin(yaw);
  return { x: x + c * bx - s * by, y: y + s * bx + c * by, z: bz + lift, yaw: yaw + byaw };
}

/** Joints holding a brick at site pose (x, y, z, yaw) from the platform pose, or null: the brick's
 * two equivalent yaws (yaw, yaw + pi) are tried and the one with the smaller roll is kept. */
export function brickJoints(robot, pose, brick) {
  const b = armBaseInSite(robot.platform, pose);
  const c = Math.cos(-b.yaw), s = Math.sin(-b.yaw);
  const dx = brick[0] - b.x, dy = brick[1] - b.y;
  const lx = c * dx - s * dy, ly = s * dx + c * dy, lz = brick[2] - b.z;
  let best = null;
  for (const yaw of [brick[3] - b.yaw, brick[3] - b.yaw + Math.PI]) {
    const q = armInverse(robot.arm, brickToolPose(lx, ly, lz, yaw));
    if (q && (!best || Math.abs(q[4]) < Math.abs(best[4]))) best = q;
  }
  return best;
}
