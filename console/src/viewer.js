// 3D replay of a build for the operator console: the robot (platform, pantograph arm driven by
// the recorded joints, gripper, the brick in it), the pallets with their remaining stacks, the
// stations, the wall built so far, the unbuilt part as a ghost and the tool path as a trail.
// Site frame: x, y on the floor, z up [m]. three.js is y-up, so the scene is rotated once.
import {
  AmbientLight, BoxGeometry, BufferGeometry, Color, CylinderGeometry, DirectionalLight, Float32BufferAttribute,
  GridHelper, Group, HemisphereLight, InstancedMesh, Line, LineBasicMaterial, Matrix4, Mesh, MeshLambertMaterial,
  Object3D, PerspectiveCamera, PlaneGeometry, Quaternion, Scene, Vector3, WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { armPoints } from "./kinematics.js";

export { armPoints, armInverse, brickJoints, armBaseInSite } from "./kinematics.js";
export { traceTimeline, planTimeline } from "./timeline.js";

const ARM_COLOUR = 0xf29a1a, DARK = 0x3a3d45, BRICK = 0xb5523b, DECK = 0x2a5a9a;
const lerp = (a, b, f) => a + (b - a) * f;
const lerpAngle = (a, b, f) => a + Math.atan2(Math.sin(b - a), Math.cos(b - a)) * f;

// Index i with times[i] <= t < times[i+1] (binary search), clamped.
function sampleIndex(times, t) {
  let lo = 0, hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (times[mid] <= t) lo = mid; else hi = mid; }
  return lo;
}

const Y = new Vector3(0, 1, 0);
// A unit cylinder (along y) placed from a to b.
function segment(mesh, a, b) {
  const va = new Vector3(...a), vb = new Vector3(...b);
  const d = vb.clone().sub(va), len = d.length();
  mesh.position.copy(va).add(vb).multiplyScalar(0.5);
  mesh.quaternion.setFromUnitVectors(Y, len > 1e-9 ? d.divideScalar(len) : Y);
  mesh.scale.set(1, Math.max(len, 1e-6), 1);
}

function boxInstances(items, material, scale = 0.985) {
  const mesh = new InstancedMesh(new BoxGeometry(1, 1, 1), material, Math.max(items.length, 1));
  const m = new Matrix4(), q = new Quaternion(), zAxis = new Vector3(0, 0, 1);
  items.forEach((b, i) => {
    q.setFromAxisAngle(zAxis, b.yaw || 0);
    m.compose(new Vector3(b.x, b.y, b.z), q,
      new Vector3((b.length || 0.215) * scale, (b.width || 0.1025) * scale, (b.height || 0.065) * 0.97));
    mesh.setMatrixAt(i, m);
  });
  mesh.count = items.length;
  return mesh;
}

/**
 * Create the viewer on a canvas.
 * replay = {
 *   robot: GET /v1/robot (null: no robot drawn),
 *   bricks: [{id, x, y, z, yaw, length, width, height, t}]  placement time t (Infinity: never placed),
 *   slots: [{x, y, z, yaw, length, width, height, t}]        pallet bricks, t = when taken,
 *   pallets: [{id, x, y, yaw, length, width, deck}], stations: [{id, x, y, yaw}],
 *   timeline: {kind: "trace" | "steps", t, pose: [[x, y, yaw, lift]], q: [[5]], hand: [brick index | -1], tool: [[x, y, z]]}
 * }
 * Returns {setTime(t), duration, placedAt(t), view(name), linkPoints(), project(p), dispose()}.
 */
export function createViewer(canvas, replay) {
  let renderer;
  try {
    renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  } catch (err) {
    throw new Error("WebGL is not available in this browser: " + err.message);
  }
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const scene = new Scene();
  scene.background = new Color(0xdfe7ef);
  const world = new Group();
  world.rotation.x = -Math.PI / 2; // site z up -> three y up
  scene.add(world);
  scene.add(new HemisphereLight(0xf4f7fb, 0x8a8478, 0.9));
  scene.add(new AmbientLight(0xffffff, 0.25));
  const sun = new DirectionalLight(0xffffff, 1.1);
  sun.position.set(8, 14, 6);
  scene.add(sun);

  const bricks = [...(replay.bricks || [])].sort((a, b) => (a.t ?? 0) - (b.t ?? 0));
  const slots = [...(replay.slots || [])].sort((a, b) => (b.t ?? 0) - (a.t ?? 0)); // latest taken first
  const tl = replay.timeline || { t: [], pose: [], q: [], hand: [], tool: [] };
  const robotGeo = replay.robot;

  const pts = bricks.map((b) => [b.x, b.y]).concat((replay.pallets || []).map((p) => [p.x, p.y]),
    (replay.stations || []).map((s) => [s.x, s.y]));
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  const bb = xs.length ? [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)] : [-2, 2, -2, 2];
  const cx = (bb[0] + bb[1]) / 2, cy = (bb[2] + bb[3]) / 2;
  const span = Math.max(bb[1] - bb[0], bb[3] - bb[2], 3);

  // floor: a neutral ground with a 1 m grid
  const floor = new Mesh(new PlaneGeometry(span * 3, span * 3), new MeshLambertMaterial({ color: 0xc9c6bd }));
  floor.position.set(cx, cy, -0.002);
  world.add(floor);
  const gsize = Math.ceil(span * 2);
  const grid = new GridHelper(gsize, gsize, 0x9c9a92, 0xb3b0a7);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(cx, cy, 0);
  world.add(grid);

  // the wall: placed bricks (count grows) and the unbuilt rest as a ghost (reverse order)
  const placed = boxInstances(bricks, new MeshLambertMaterial({ color: BRICK }));
  placed.name = "placed-bricks";
  world.add(placed);
  const ghost = boxInstances([...bricks].reverse(), new MeshLambertMaterial({ color: 0x8fa3bf, transparent: true, opacity: 0.22, depthWrite: false }));
  ghost.name = "unbuilt-bricks";
  world.add(ghost);

  // pallets: decks and the bricks still on them
  for (const p of replay.pallets || []) {
    const deck = new Mesh(new BoxGeometry(p.length || 1.2, p.width || 0.8, p.deck || 0.144), new MeshLambertMaterial({ color: 0xa27b4c }));
    deck.position.set(p.x, p.y, (p.deck || 0.144) / 2);
    deck.rotation.z = p.yaw || 0;
    world.add(deck);
  }
  const stack = boxInstances(slots, new MeshLambertMaterial({ color: 0xc0664f }));
  stack.name = "pallet-bricks";
  world.add(stack);
  // stations: a green disc and heading mark at each stop
  const stMat = new MeshLambertMaterial({ color: 0x2a9d4b, transparent: true, opacity: 0.75 });
  for (const s of replay.stations || []) {
    const disc = new Mesh(new CylinderGeometry(0.2, 0.2, 0.01, 24), stMat);
    disc.rotation.x = Math.PI / 2;
    disc.position.set(s.x, s.y, 0.005);
    world.add(disc);
    const mark = new Mesh(new BoxGeometry(0.45, 0.05, 0.012), stMat);
    mark.position.set(s.x + 0.225 * Math.cos(s.yaw || 0), s.y + 0.225 * Math.sin(s.yaw || 0), 0.008);
    mark.rotation.z = s.yaw || 0;
    world.add(mark);
  }

  // the tool path so far
  const trailPts = tl.tool && tl.tool.length === tl.t.length ? tl.tool : [];
  const trail = new Line(new BufferGeometry(), new LineBasicMaterial({ color: 0x1f5fbf }));
  trail.geometry.setAttribute("position", new Float32BufferAttribute(new Float32Array(trailPts.flat()), 3));
  trail.geometry.setDrawRange(0, 0);
  world.add(trail);

  // the robot
  const platformG = new Group();
  world.add(platformG);
  const armBase = new Group();
  const markers = {};
  const links = {};
  let gripper = null, handBrick = null;
  if (robotGeo) {
    const pf = robotGeo.platform, dr = robotGeo.draw || {};
    const deck = new Mesh(new BoxGeometry(pf.length, pf.width, 0.1), new MeshLambertMaterial({ color: DECK }));
    deck.position.z = pf.height - 0.05;
    platformG.add(deck);
    const body = new Mesh(new BoxGeometry(pf.length - 0.2, pf.width - 0.2, pf.height - 0.22), new MeshLambertMaterial({ color: 0x33333d }));
    body.position.z = (pf.height - 0.1) / 2 + 0.12;
    platformG.add(body);
    const wheelGeo = new CylinderGeometry(pf.wheel_radius, pf.wheel_radius, pf.wheel_width, 20);
    for (const w of pf.wheels) {
      const wh = new Mesh(wheelGeo, new MeshLambertMaterial({ color: 0x1a1a1a }));
      wh.position.set(w.position[0], w.position[1], pf.wheel_radius);
      platformG.add(wh); // cylinder axis = y: the axle
    }
    for (const j of pf.jacks || []) {
      const jack = new Mesh(new CylinderGeometry(0.04, 0.04, 0.12, 12), new MeshLambertMaterial({ color: 0x999999 }));
      jack.rotation.x = Math.PI / 2;
      jack.position.set(j[0], j[1], 0.06);
      platformG.add(jack);
    }
    const [bx, by, bz, byaw] = pf.arm_base;
    armBase.position.set(bx, by, bz);
    armBase.rotation.z = byaw;
    platformG.add(armBase);
    const armMat = new MeshLambertMaterial({ color: ARM_COLOUR }), darkMat = new MeshLambertMaterial({ color: DARK });
    const rod = (name, r, mat) => { const m = new Mesh(new CylinderGeometry(r, r, 1, 16), mat); m.name = name; armBase.add(m); links[name] = m; return m; };
    rod("column", dr.column_radius || 0.12, armMat);
    rod("link_OE", dr.link_radius || 0.03, armMat);
    rod("link_DC", dr.short_link_radius || 0.025, armMat);
    rod("link_CF", dr.short_link_radius || 0.025, armMat);
    rod("link_EG", dr.link_radius || 0.03, armMat);
    rod("wrist", dr.wrist_radius || 0.04, darkMat);
    const ch = dr.carriage_half || [0.05, 0.08, 0.05], sh = dr.slider_half || [0.03, 0.05, 0.03];
    links.carriage = new Mesh(new BoxGeometry(2 * ch[0], 2 * ch[1], 2 * ch[2]), darkMat);
    links.slider = new Mesh(new BoxGeometry(2 * sh[0], 2 * sh[1], 2 * sh[2]), darkMat);
    armBase.add(links.carriage, links.slider);
    for (const k of ["O", "C", "D", "E", "F", "G", "H", "P"]) { markers[k] = new Object3D(); markers[k].name = `point_${k}`; armBase.add(markers[k]); }
    // gripper: its frame is the tool frame (x = roll axis n, y = s, z = a), origin at H
    gripper = new Group();
    gripper.name = "gripper";
    armBase.add(gripper);
    const [g, ts, ta] = robotGeo.arm.tool_offset;
    const fw = robotGeo.gripper.finger_length;
    const gh = dr.gripper_half || [0.02, 0.06, 0.15];
    const palm = new Mesh(new BoxGeometry(2 * gh[0], 2 * gh[1], 2 * gh[2]), darkMat);
    palm.position.set(Math.max(g - fw, 0.02), 0, 0);
    gripper.add(palm);
    const jy = (dr.jaw_half_yz || [0.08, 0.01]);
    for (const side of [-1, 1]) {
      const jaw = new Mesh(new BoxGeometry(fw, 2 * jy[0], 2 * jy[1]), darkMat);
      jaw.position.set(g - fw / 2, 0, side * (dr.jaw_offset || 0.06));
      gripper.add(jaw);
    }
    // the held brick: brick frame = tool frame @ M (motion.arm.BRICK_FROM_TOOL), at P
    handBrick = new Mesh(new BoxGeometry(1, 1, 1), new MeshLambertMaterial({ color: 0xd0603f }));
    handBrick.name = "hand-brick";
    handBrick.position.set(g, ts, ta);
    handBrick.quaternion.setFromRotationMatrix(new Matrix4().set(0, 0, -1, 0, 0, -1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1));
    handBrick.visible = false;
    gripper.add(handBrick);
  }

  const times = tl.t || [];
  const lastPlaced = bricks.reduce((m, b) => (Number.isFinite(b.t) ? Math.max(m, b.t) : m), 0);
  const duration = Math.max(times.length ? times[times.length - 1] : 0, lastPlaced);

  const camera = new PerspectiveCamera(45, 1, 0.05, 800);
  const controls = new OrbitControls(camera, canvas);
  controls.listenToKeyEvents(canvas); // arrows pan; shift + arrows rotate
  controls.keyPanSpeed = 20;

  // three.js coordinates of a site point
  const toThree = (p) => world.localToWorld(new Vector3(p[0], p[1], p[2]));
  function look(target, offset) {
    const t = toThree(target);
    controls.target.copy(t);
    camera.position.copy(toThree([target[0] + offset[0], target[1] + offset[1], target[2] + offset[2]]));
    controls.update();
  }

  function resize() {
    const w = canvas.clientWidth || 640, h = canvas.clientHeight || 400;
    const size = renderer.getSize(new Vector3());
    if (size.x !== w || size.y !== h) renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }

  function placedAt(t) {
    let lo = 0, hi = bricks.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if ((bricks[mid].t ?? 0) <= t) lo = mid + 1; else hi = mid; }
    return lo;
  }
  function remainingAt(t) { // slots sorted by t descending: those taken after t come first
    let lo = 0, hi = slots.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if ((slots[mid].t ?? 0) > t) lo = mid + 1; else hi = mid; }
    return lo;
  }

  let current = 0, state = { pose: [0, 0, 0, 0], q: null, hand: -1, index: 0 };
  function sample(t) {
    if (!times.length) return state;
    const i = sampleIndex(times, t), j = Math.min(i + 1, times.length - 1);
    const f = j > i ? Math.min(1, Math.max(0, (t - times[i]) / (times[j] - times[i]))) : 0;
    const p0 = tl.pose[i], p1 = tl.pose[j];
    const pose = [lerp(p0[0], p1[0], f), lerp(p0[1], p1[1], f), lerpAngle(p0[2], p1[2], f), lerp(p0[3] || 0, p1[3] || 0, f)];
    const q = tl.q[i].map((v, k) => lerp(v, tl.q[j][k], f));
    return { pose, q, hand: tl.hand[i], index: i };
  }

  function poseArm(q) {
    const P = armPoints(robotGeo.arm, q);
    for (const k of Object.keys(markers)) markers[k].position.set(...P[k]);
    const base = [0, 0, 0], axis = [0, 0, robotGeo.arm.pivot_z];
    segment(links.column, base, axis);
    segment(links.link_OE, P.O, P.E);
    segment(links.link_DC, P.D, P.C);
    segment(links.link_CF, P.C, P.F);
    segment(links.link_EG, P.E, P.G);
    segment(links.wrist, P.G, P.H);
    const c1 = Math.cos(q[0]), s1 = Math.sin(q[0]);
    links.carriage.position.set(robotGeo.arm.pivot_r * c1, robotGeo.arm.pivot_r * s1, robotGeo.arm.pivot_z + q[1]);
    links.carriage.rotation.z = q[0];
    links.slider.position.set(...P.C);
    links.slider.rotation.z = q[0];
    gripper.position.set(...P.H);
    gripper.quaternion.setFromRotationMatrix(new Matrix4().makeBasis(new Vector3(...P.n), new Vector3(...P.s), new Vector3(...P.a)));
  }

  function setTime(t) {
    current = Math.max(0, Math.min(t, duration));
    placed.count = placedAt(current);
    ghost.count = bricks.length - placed.count;
    stack.count = remainingAt(current);
    state = sample(current);
    platformG.position.set(state.pose[0], state.pose[1], state.pose[3] || 0);
    platformG.rotation.z = state.pose[2];
    if (robotGeo && state.q) {
      poseArm(state.q);
      const b = state.hand >= 0 ? replay.bricks[state.hand] : null;
      handBrick.visible = !!b;
      if (b) handBrick.scale.set(b.length || 0.215, b.width || 0.1025, b.height || 0.065);
    }
    if (trailPts.length) trail.geometry.setDrawRange(0, state.index + 1);
    render();
  }

  const views = {
    site: () => look([cx, cy, 0.6], [span * 0.75, -span * 0.95, span * 0.75]),
    station: () => { const p = state.pose; look([p[0], p[1], 1.5], [4.6 * Math.cos(p[2] - 2.2), 4.6 * Math.sin(p[2] - 2.2), 2.4]); },
    arm: () => {
      const P = markers.P ? markers.P.getWorldPosition(new Vector3()) : toThree([state.pose[0], state.pose[1], 1]);
      const site = world.worldToLocal(P.clone());
      const yaw = state.pose[2];
      look([site.x, site.y, site.z], [1.6 * Math.cos(yaw - 1.9), 1.6 * Math.sin(yaw - 1.9), 0.9]);
    },
  };
  let viewName = "site";
  function view(name) { (views[name] || views.site)(); viewName = views[name] ? name : "site"; render(); }

  function render() { resize(); renderer.render(scene, camera); }
  controls.addEventListener("change", render);
  const zoomKeys = (e) => {
    if (e.key !== "+" && e.key !== "=" && e.key !== "-") return;
    const f = e.key === "-" ? 1.15 : 1 / 1.15;
    camera.position.sub(controls.target).multiplyScalar(f).add(controls.target);
    controls.update();
    e.preventDefault();
  };
  canvas.addEventListener("keydown", zoomKeys);
  window.addEventListener("resize", render);
  views.site();
  setTime(0);

  return {
    setTime, duration, placedAt, remainingAt, render, view, get viewName() { return viewName; },
    get time() { return current; }, get joints() { return state.q; }, get hand() { return state.hand; },
    brickCount: bricks.length, hasRobot: !!robotGeo,
    /** When brick ``id`` is placed [s or steps], or null (never placed / unknown). */
    brickTime(id) { const b = bricks.find((x) => x.id === id); return b && Number.isFinite(b.t) ? b.t : null; },
    /** The arm's points O..P in the site frame [m], read back from the scene graph. */
    linkPoints() {
      const out = {};
      for (const [k, m] of Object.entries(markers)) { const v = world.worldToLocal(m.getWorldPosition(new Vector3())); out[k] = [v.x, v.y, v.z]; }
      return out;
    },
    /** Canvas pixel (CSS px from its top left) of a site point [m]. */
    project(p) {
      const v = toThree(p).project(camera);
      return [(v.x + 1) / 2 * canvas.clientWidth, (1 - v.y) / 2 * canvas.clientHeight];
    },
    dispose() {
      controls.dispose();
      canvas.removeEventListener("keydown", zoomKeys);
      window.removeEventListener("resize", render);
      renderer.dispose();
    },
  };
}
