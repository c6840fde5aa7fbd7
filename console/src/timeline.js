// The replay's timeline: samples of the platform pose, the arm's joints and the brick in the
// gripper, from a simulation trace (wallbuilder/trace@1) or, for a plan job without one, from
// the build order along the stations (one step per brick: pick, carry, place).
import { brickJoints } from "./kinematics.js";

/**
 * A timeline from a trace. trace.columns names the frame fields: t [s], x, y [m], yaw [rad],
 * theta1, d2, d3, theta4, theta5, lev_* (jack strokes [m]), brick_in_hand (id | null), tool_x/y/z [m].
 * brickIndex: Map id -> index into the replay's bricks. Returns {t, pose, q, hand, tool, kind: "trace"}.
 */
export function traceTimeline(trace, brickIndex, robot) {
  const col = Object.fromEntries((trace.columns || []).map((c, i) => [c, i]));
  const at = (name, dflt) => (col[name] !== undefined ? col[name] : dflt);
  const it = at("t", 0), ix = at("x", 1), iy = at("y", 2), iyaw = at("yaw", 3);
  const iq = ["theta1", "d2", "d3", "theta4", "theta5"].map((n, k) => at(n, 4 + k));
  const ilev = ["lev_fl", "lev_fr", "lev_rl", "lev_rr"].map((n) => col[n]).filter((v) => v !== undefined);
  const ihand = col.brick_in_hand, itool = col.tool_x;
  const nominal = robot ? robot.platform.stroke_nominal : 0;
  const frames = trace.frames || [];
  const out = { kind: "trace", t: new Float64Array(frames.length), pose: [], q: [], hand: new Int32Array(frames.length), tool: [] };
  frames.forEach((f, i) => {
    out.t[i] = f[it];
    // the chassis' lift over the platform frame: the jacks' mean stroke above nominal (flat floor)
    const lift = ilev.length ? ilev.reduce((a, k) => a + f[k], 0) / ilev.length - nominal : 0;
    out.pose.push([f[ix], f[iy], f[iyaw], lift]);
    out.q.push(iq.map((k) => f[k]));
    const id = ihand !== undefined ? f[ihand] : null;
    out.hand[i] = id != null && brickIndex.has(id) ? brickIndex.get(id) : -1;
    if (itool !== undefined) out.tool.push([f[itool], f[itool + 1], f[itool + 2]]);
  });
  return out;
}

/**
 * A timeline of the build order for a plan job: brick k (in `seq` order) is picked at step k
 * and placed at step k + 0.5, the vehicle standing at the brick's station.
 * bricks: the replay's bricks sorted by seq; stationOf: Map brick id -> station {x, y, yaw};
 * picks: Map brick id -> pick pose [x, y, z, yaw] (the program's pick tasks).
 * Sets each brick's t (placed) and returns the timeline and the pick times by brick id.
 */
export function planTimeline(robot, bricks, stationOf, picks) {
  const home = robot ? robot.arm.joints.map((j) => j.home ?? 0) : [0, 0, 0.2, 0, 0];
  const out = { kind: "steps", t: [], pose: [], q: [], hand: [], tool: [] };
  const taken = new Map();
  let last = home;
  const push = (t, pose, q, hand) => { out.t.push(t); out.pose.push(pose); out.q.push(q); out.hand.push(hand); };
  bricks.forEach((b, k) => {
    const st = stationOf.get(b.id);
    b.t = k + 0.5;
    taken.set(b.id, k);
    if (!st) return;
    const pose = [st.x, st.y, st.yaw || 0, 0];
    const pick = picks.get(b.id);
    const qPick = (robot && pick && brickJoints(robot, pose, pick)) || last;
    const qPlace = (robot && brickJoints(robot, pose, [b.x, b.y, b.z, b.yaw || 0])) || qPick;
    push(k, pose, qPick, k);
    push(k + 0.5, pose, qPlace, k);
    push(k + 0.5 + 1e-6, pose, qPlace, -1);
    last = qPlace;
  });
  if (!out.t.length) push(0, [0, 0, 0, 0], home, -1);
  out.t = Float64Array.from(out.t);
  out.hand = Int32Array.from(out.hand);
  return { timeline: out, taken };
}
