// 3D replay of a simulated build for the operator console.
// Site frame: x, y on the floor, z up [m]. three.js is y-up, so the scene is rotated once.
import {
  AmbientLight, BoxGeometry, Color, CylinderGeometry, DirectionalLight, GridHelper, Group,
  InstancedMesh, Matrix4, Mesh, MeshLambertMaterial, Object3D, PerspectiveCamera, Quaternion,
  Scene, SphereGeometry, Vector3, WebGLRenderer, BufferGeometry, Line, LineBasicMaterial,
  Float32BufferAttribute,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

function lerp(a, b, f) { return a + (b - a) * f; }

// Index i with times[i] <= t < times[i+1] (binary search), clamped.
function sampleIndex(times, t) {
  let lo = 0, hi = times.length - 1;
  if (t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/**
 * Create the viewer on a canvas.
 * replay = {
 *   bricks: [{x, y, z, yaw, length, width, height, t}],   // placement time t [s], sorted or not
 *   walls: [{start: [x, y], end: [x, y], thickness, height, base_z}],
 *   t: [..] sample times [s], platform: [[x, y, yaw]..], tool: [[x, y, z]..] (site frame, optional)
 * }
 * Returns {setTime(t), duration, dispose(), placedAt(t)}.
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
  scene.background = new Color(0xf3f5f8);
  const world = new Group();
  world.rotation.x = -Math.PI / 2; // site z up -> three y up
  scene.add(world);
  scene.add(new AmbientLight(0xffffff, 0.65));
  const sun = new DirectionalLight(0xffffff, 0.9);
  sun.position.set(8, 14, 6);
  scene.add(sun);

  const bricks = [...(replay.bricks || [])].sort((a, b) => (a.t ?? 0) - (b.t ?? 0));
  const pts = bricks.map((b) => [b.x, b.y]).concat((replay.walls || []).flatMap((w) => [w.start, w.end]));
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  const cx = xs.length ? (Math.min(...xs) + Math.max(...xs)) / 2 : 0;
  const cy = ys.length ? (Math.min(...ys) + Math.max(...ys)) / 2 : 0;
  const span = xs.length ? Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys), 2) : 5;

  const grid = new GridHelper(Math.ceil(span * 1.6), Math.ceil(span * 1.6), 0xb8bec8, 0xdde1e7);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(cx, cy, 0);
  world.add(grid);

  // Placed bricks: one instanced mesh, its count is the number placed so far.
  const unit = new BoxGeometry(1, 1, 1);
  const brickMat = new MeshLambertMaterial({ color: 0xb5523b });
  const mesh = new InstancedMesh(unit, brickMat, Math.max(bricks.length, 1));
  const m = new Matrix4(), q = new Quaternion(), zAxis = new Vector3(0, 0, 1);
  bricks.forEach((b, i) => {
    q.setFromAxisAngle(zAxis, b.yaw || 0);
    m.compose(new Vector3(b.x, b.y, b.z), q,
      new Vector3((b.length || 0.215) * 0.985, (b.width || 0.1025) * 0.985, (b.height || 0.065) * 0.97));
    mesh.setMatrixAt(i, m);
  });
  mesh.count = 0;
  world.add(mesh);

  // The robot: platform box, arm column and the tool point.
  const robot = new Group();
  const platform = new Mesh(new BoxGeometry(1.6, 1.2, 0.5), new MeshLambertMaterial({ color: 0x2f6fb0 }));
  platform.position.z = 0.25;
  robot.add(platform);
  world.add(robot);
  const tool = new Mesh(new SphereGeometry(0.06, 16, 12), new MeshLambertMaterial({ color: 0xf2a900 }));
  world.add(tool);
  const armLine = new Line(new BufferGeometry(), new LineBasicMaterial({ color: 0x333333 }));
  armLine.geometry.setAttribute("position", new Float32BufferAttribute(new Float32Array(6), 3));
  world.add(armLine);
  const column = new Mesh(new CylinderGeometry(0.08, 0.08, 1, 12), new MeshLambertMaterial({ color: 0x555555 }));
  column.rotation.x = Math.PI / 2;
  world.add(column);

  const times = replay.t || [];
  const hasPath = times.length > 0 && (replay.platform || []).length === times.length;
  // Bricks never placed carry t = Infinity: they are never shown and do not stretch the timeline.
  const lastPlaced = bricks.reduce((m, b) => (Number.isFinite(b.t) ? Math.max(m, b.t) : m), 0);
  const duration = Math.max(times.length ? times[times.length - 1] : 0, lastPlaced);

  const camera = new PerspectiveCamera(45, 1, 0.05, 500);
  camera.position.set(cx + span * 0.9, span * 0.8, -cy + span * 0.9);
  const controls = new OrbitControls(camera, canvas);
  controls.target.set(cx, 0.5, -cy);
  controls.update();

  function resize() {
    const w = canvas.clientWidth || 640, h = canvas.clientHeight || 400;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }

  function placedAt(t) {
    let lo = 0, hi = bricks.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if ((bricks[mid].t ?? 0) <= t) lo = mid + 1; else hi = mid; }
    return lo;
  }

  let current = 0;
  function setTime(t) {
    current = Math.max(0, Math.min(t, duration));
    mesh.count = placedAt(current);
    mesh.instanceMatrix.needsUpdate = true;
    if (hasPath) {
      const i = sampleIndex(times, current), j = Math.min(i + 1, times.length - 1);
      const f = j > i ? (current - times[i]) / (times[j] - times[i]) : 0;
      const p0 = replay.platform[i], p1 = replay.platform[j];
      robot.position.set(lerp(p0[0], p1[0], f), lerp(p0[1], p1[1], f), 0);
      robot.rotation.z = lerp(p0[2], p1[2], f);
      if (replay.tool && replay.tool.length === times.length) {
        const a = replay.tool[i], b = replay.tool[j];
        tool.position.set(lerp(a[0], b[0], f), lerp(a[1], b[1], f), lerp(a[2], b[2], f));
        const pos = armLine.geometry.attributes.position;
        pos.setXYZ(0, robot.position.x, robot.position.y, 0.5);
        pos.setXYZ(1, tool.position.x, tool.position.y, tool.position.z);
        pos.needsUpdate = true;
        column.position.set(robot.position.x, robot.position.y, 0.5 + 0.5);
      }
    }
    render();
  }

  function render() { resize(); renderer.render(scene, camera); }
  controls.addEventListener("change", render);
  window.addEventListener("resize", render);
  setTime(0);

  return {
    setTime, duration, placedAt, render, get time() { return current; }, brickCount: bricks.length,
    dispose() {
      controls.dispose();
      window.removeEventListener("resize", render);
      renderer.dispose();
    },
  };
}
