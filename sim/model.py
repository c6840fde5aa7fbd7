r"""The MuJoCo model of the construction robot, generated from the robot description with MjSpec.

Nothing here repeats a number of ``data/robots/construction-robot.yaml``: every length, mass,
inertia, range and sensor position is read from :class:`motion.robot.Robot`. The few modelling
constants below (``MODEL_*``) are choices of the simulation itself (solver settings, the mass of
parts the description does not list), each documented.

Kinematic tree (site frame: x, y on the floor, z up)::

    world
     +- floor, reflectors, obstacles, the current station's pallets (deck box + one mesh of the
     |  remaining bricks), the placed wall (static meshes, merged beyond MODEL_MAX_BATCHES) and a
     |  small pool of placed-brick boxes
     +- base            joints base_x, base_y (slide), base_yaw (hinge z)  -- planar base
         +- steering    hinge z: the common steering transmission (a virtual axis, no geometry)
         +- wheel_*     hinge about the axle: the two driven diagonal wheels
         +- chassis     joints lev_z (slide z), lev_roll (hinge x), lev_pitch (hinge y)
             +- chassis_warp  slide z: the warp mode of the 4-point support (stiff, damped)
             |          the four jacks lev_* are fixed tendons over these four joints
             +- motor_<axis>  hinge | slide: the motor side of each compliant arm axis (its
             |          rotor's armature; tendon trans_<axis> = link side - motor side)
             +- column  hinge z: theta1 (arm base frame at platform.arm_base)
                 +- carriage  slide z: d2          +- link_OE  hinge -w at O (passive)
                     +- slider  slide u: d3            +- link_DC  hinge -w at D (passive)
                        (site C_drive)                 +- link_EG  hinge -w at E (passive)
                                                           +- wrist  hinge w at G: theta4_link
                                                               +- flange hinge n: theta5
                                                                   +- gripper, hand_brick,
                                                                      site tool (point P)

Choices, and why:

* **Planar base** (``base_x, base_y, base_yaw``) instead of wheel-floor contacts: omni wheels in
  contact are slow and noisy to simulate and add nothing to what is measured here. The wheels
  and the steering are real joints with drive models (the vehicle group's 3 axes); the plant
  (:mod:`sim.plant`) maps their speeds to the base's planar velocity with the paper's wheel
  kinematics plus a seeded slip, through stiff velocity actuators on the base joints. When the
  vehicle is parked (levelling jacks down) the base joints get a very large implicit damping
  (:meth:`SimModel.park`).
* **Levelling** as a linearised 4-jack mechanism without constraints: the chassis has joints
  for height, roll, pitch and the support's warp mode (a stiff, damped spring: the chassis'
  torsion on four feet), and each jack's stroke is the fixed tendon
  ``s_i = z + py_i roll - px_i pitch + w_i warp`` (plus ``s_nominal`` minus the local floor
  height under the jack, :meth:`SimModel.set_floor`); the jack drives are tendon actuators.
  (Jack bodies tied to the chassis by equality constraints made light bodies on soft
  constraints under stiff drives, which vibrated.) The linearisation error is of order
  ``angle^3`` (< 1e-6 rad at 1 deg).
* **Pantograph as a closed chain**: links OE, DC, EG hang off the pivot O as a tree; the
  parallelogram's fourth link CF is the joint equality ``q(D) = q(E)`` (DC stays parallel to EG)
  and the input point C on link DC is tied to the end of the d2/d3 slides by a connect equality
  (site ``C_link`` == site ``C_drive``). The pitch joint ``theta4_link`` sits on link EG; the
  description's ``beta = 90deg - alpha1 + alpha2 + theta4`` makes the roll axis counter-rotate
  with EG, i.e. the pitch motor drives the wrist through a transmission across the linkage:
  the axis theta4 is the fixed tendon ``q(theta4_link) - 2 q(O) - 2 q(E)``, its drive a
  tendon actuator (the transmission's reaction acts on the linkage joints) and its encoder
  reads the tendon (:meth:`SimModel.axis_positions`).
* **Gripper**: the held brick is the body ``hand_brick`` fixed under the gripper; grasping sets
  its pose in the gripper to the pallet brick's actual relative pose (so pick errors carry
  over) and its mass to the brick's; releasing records its world pose and sets the mass back to
  a negligible value. No free body, no contact: cheap and deterministic.
* **Drives** (:mod:`sim.drives`): two actuators per axis (the converter's speed loop or V/f
  slip line, P and I parts), the motors' rotor inertia reflected through gear or screw as
  armature (it dominates the axes' local inertia and keeps the stiff loops clear of the closed
  chain's soft constraints).
* **Compliant transmissions** (:mod:`sim.transmission`): an arm axis with a ``transmission``
  in the description gets a motor joint of its own (``motor_<axis>``, a slide or hinge on a
  massless body on the chassis: only its armature, the reflected rotor, matters), where the
  drive acts and the motor encoder reads (:attr:`SimModel.P`), tied to the link side
  (:attr:`SimModel.P_link`: the joint, or theta4's tendon across the linkage) by the tendon
  ``trans_<axis>`` with the transmission's stiffness, damping and dead band (backlash).
  The tool point follows the link side: what winds up or rings there no encoder sees.
* **Placed bricks do not slow the step**: a placed brick first goes into a pool of
  ``pool_size`` pre-allocated static boxes; :meth:`SimModel.flush` (between stations, or when
  the pool is full) merges the pool into one static mesh and recompiles from the spec (the
  state is carried over); beyond ``MODEL_MAX_BATCHES`` meshes they are merged into one, so the
  geom count stays bounded whatever the number of bricks. Contacts are disabled altogether
  (nothing in the measured behaviour needs them).
"""
from __future__ import annotations

import logging
import math

import mujoco
import numpy as np

from motion.robot import Robot
from sim.errors import ModelBuildError
from sim.model_build import ModelSpecBuilder
from sim.model_constants import *  # noqa: F403 (re-exported: sim.model.MODEL_* as before)
from sim.model_constants import _link_terms  # noqa: F401
from sim.model_wall import HandAndWall
from sim.scene import BRICK_RGBA, PALLET_RGBA, PalletScene, Scene, _mat_to_quat, box_mesh, quat_z  # noqa: F401
from sim.transmission import transmissions

log = logging.getLogger(__name__)

# ----------------------------------------------------------------- the model
class SimModel(ModelSpecBuilder, HandAndWall):
    """The compiled MuJoCo model and its data, with the index maps the plant needs.

    ``axis_names`` lists the 12 driven axes in controller order (arm 5, vehicle 3, levelling 4);
    ``actuator`` / ``qpos_adr`` / ``dof_adr`` give their MuJoCo indices (arrays, same order).
    """

    def __init__(self, robot: Robot, scene: Scene | None = None, *, timestep: float | None = None,
                 pool_size: int = MODEL_POOL_SIZE) -> None:
        self.robot = robot
        self._arm_base: np.ndarray | None = None  # cached arm_base_matrix (tool_point_arm)
        self._arm_base_rz: tuple | None = None  # (cos, sin of its yaw, x, y, z): tool_point_arm_xyz
        self.scene = scene or Scene()
        self.timestep = float(timestep or robot.control.servo_period or MODEL_TIMESTEP)
        self.pool_size = int(pool_size)
        self.batches: list[tuple[np.ndarray, np.ndarray]] = []  # flushed placed bricks
        self.pool: list[tuple[np.ndarray, np.ndarray]] = []  # (pose (4,), size (3,)) not yet flushed
        self._pallet_dirty: set[int] = set()
        self.recompiles = 0
        self.on_recompile: list = []  # callbacks(sim_model) after a flush recompiled the model
        self.drive_params: dict = {}  # axis name -> sim.drives.AxisDrive (set by apply_drives)
        # axis name -> sim.transmission.Transmission: compliant arm axes (motor joint + spring)
        self.transmissions = transmissions(robot)
        try:
            self.spec = self._build_spec()
            self.model = self.spec.compile()
        except ModelBuildError:
            raise
        except Exception as exc:  # MuJoCo compile errors are ValueError
            raise ModelBuildError(f"MuJoCo model could not be compiled: {exc}") from exc
        self.data = mujoco.MjData(self.model)
        self._index()
        self.reset_home()

    # ------------------------------------------------------------ naming
    @property
    def axis_names(self) -> tuple[str, ...]:
        return self.group_axes["arm"] + self.group_axes["vehicle"] + self.group_axes["leveling"]

    @property
    def group_axes(self) -> dict[str, tuple[str, ...]]:
        r = self.robot
        return {
            "arm": tuple(a.name for a in r.arm_axes),
            "vehicle": tuple(a.name for a in r.platform.drive_axes) + (r.platform.steering.name,),
            "leveling": tuple(f"lev_{n}" for n in r.leveling.names),
        }

    def axis_specs(self) -> list:
        """The description's AxisSpec per driven axis, in :attr:`axis_names` order."""
        r = self.robot
        lev = r.leveling
        out = list(r.arm_axes) + list(r.platform.drive_axes) + [r.platform.steering]
        for n in lev.names:
            out.append(type(r.arm_axes[0])(f"lev_{n}", "prismatic", lev.stroke_min, lev.stroke_max,
                                           lev.speed, lev.a_max, lev.j_max, lev.encoder, lev.drive,
                                           lev.stroke_nominal))
        return out

    def _drive_on_tendon(self, name: str) -> bool:
        """The axis' drive acts on a tendon (the rigid theta4 transmission, the jacks)."""
        return (name == "theta4" and name not in self.transmissions) or name.startswith("lev_")

    def reflected_inertia(self, axis_spec) -> float:
        """The motor rotor's inertia seen at the axis [kg m^2 | kg]: the description's
        ``drives.<preset>.rotor_inertia`` times gear_ratio^2 (revolute) or (2 pi / lead)^2
        (ball screw). Modelled as the joint's (or tendon's) armature."""
        raw = (self.robot.raw.get("drives") or {}).get(axis_spec.drive) or {}
        jm = float(raw.get("rotor_inertia", 0.0))
        enc = axis_spec.encoder
        ratio = 2.0 * math.pi / enc.lead if enc.lead is not None else float(enc.gear_ratio or 1.0)
        return jm * ratio * ratio

    # ------------------------------------------------------------ indices
    def _warp_signs(self) -> np.ndarray:
        """Warp-mode sign of each jack: + for front-left/rear-right, - for the other diagonal."""
        pos = np.asarray(self.robot.leveling.positions, dtype=float)
        return np.sign(pos[:, 0] * pos[:, 1])

    def _index(self) -> None:
        m = self.model
        jid = lambda n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)  # noqa: E731
        qa = lambda n: int(m.jnt_qposadr[jid(n)])  # noqa: E731
        da = lambda n: int(m.jnt_dofadr[jid(n)])  # noqa: E731
        names = self.axis_names
        n_ax = len(names)
        # every axis position is linear in qpos: axis = P qpos + offset (theta4 through its
        # transmission, the jacks as tendons over the chassis joints); velocities: V qvel
        P = np.zeros((n_ax, m.nq))
        V = np.zeros((n_ax, m.nv))
        lev = self.robot.leveling
        self.lev_positions = np.asarray(lev.positions, dtype=float)
        warp = self._warp_signs()
        P_link = np.zeros((n_ax, m.nq))
        V_link = np.zeros((n_ax, m.nv))
        for i, name in enumerate(names):
            if name in ARM_JOINTS:
                for jn, c in _link_terms(name):
                    P_link[i, qa(jn)] += c
                    V_link[i, da(jn)] += c
            if name in self.transmissions:  # the motor encoder and the drive see the motor side
                terms = [(f"motor_{name}", 1.0)]
            elif name == "theta4":
                terms = _link_terms(name)
            elif name.startswith("lev_"):
                j = [f"lev_{n}" for n in lev.names].index(name)
                px, py = self.lev_positions[j]
                terms = [("lev_z", 1.0), ("lev_roll", py), ("lev_pitch", -px), ("lev_warp", warp[j])]
            else:
                terms = [(name, 1.0)]
            for jn, c in terms:
                P[i, qa(jn)] += c
                V[i, da(jn)] += c
        self.P, self.V = P, V
        # link-side arm axis coordinates (rows of the arm axes; the others zero): P_link qpos -
        # P qpos is each transmission's deflection
        self.P_link = P_link
        # the force directions that hold the machine: the link side where a transmission is
        # compliant (its spring carries the load), else the drive's own coordinate
        self.hold_V = V.copy()
        for n in self.transmissions:
            self.hold_V[names.index(n)] = V_link[names.index(n)]
        self.motor_qpos = np.array([qa(f"motor_{n}") for n in ARM_JOINTS if n in self.transmissions], dtype=int)
        self.motor_axis_idx = np.array([ARM_JOINTS.index(n) for n in ARM_JOINTS if n in self.transmissions],
                                       dtype=int)
        # the drives' transmission coordinates (what each speed loop measures): the axes
        self.trn_P, self.trn_V = P, V
        if not hasattr(self, "offset"):
            self.offset = np.zeros(n_ax)
            self.offset[8:12] = lev.stroke_nominal
        own = lambda n: (f"motor_{n}" if n in self.transmissions else "theta4_link" if n == "theta4"  # noqa: E731
                         else "lev_z" if n.startswith("lev_") else n)
        self.qpos_adr = np.array([qa(own(n)) for n in names])
        self.dof_adr = np.array([da(own(n)) for n in names])
        self.actuator = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"drive_{n}")
                                  for n in names])
        self.actuator_i = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"drivei_{n}")
                                    for n in names])
        self.act_adr = np.array([m.actuator_actadr[a] for a in self.actuator_i])
        self.traction = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"traction_{n}")
                                  for n in BASE_JOINTS])
        self.base_qpos = np.array([qa(n) for n in BASE_JOINTS])
        self.base_dof = np.array([da(n) for n in BASE_JOINTS])
        self.chassis_qpos = np.array([qa(n) for n in CHASSIS_JOINTS + ("lev_warp",)])
        self.passive_qpos = np.array([qa(n) for n in PASSIVE_JOINTS])
        self.arm_qpos = np.array([qa(n) for n in ARM_JOINTS if n != "theta4"])
        self.arm_qpos_idx = np.array([0, 1, 2, 4])
        eq = lambda n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, n)  # noqa: E731
        self.site_tool = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "tool")
        self.site_laser = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "laser")
        self.site_platform = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "platform")
        self.body_column = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "column")
        self.body_chassis = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "chassis")
        self.body_gripper = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "gripper")
        self.body_hand = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "hand_brick")
        self.geom_hand = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "hand_brick")
        self.geom_pool = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"pool_{k}")
                                   for k in range(self.pool_size)], dtype=int)

    def axis_positions(self, data: mujoco.MjData | None = None, out: np.ndarray | None = None) -> np.ndarray:
        """(12,) true positions of the driven axes [rad | m]: ``P qpos + offset``."""
        d = data or self.data
        out = np.dot(self.P, d.qpos, out=out)
        out += self.offset
        return out

    def axis_velocities(self, data: mujoco.MjData | None = None, out: np.ndarray | None = None) -> np.ndarray:
        """(12,) true velocities of the driven axes [rad/s | m/s]."""
        d = data or self.data
        return np.dot(self.V, d.qvel, out=out)

    # ------------------------------------------------------------ state setters
    def passive_from_arm(self, q) -> np.ndarray:
        """Linkage joint angles (link_O, link_D, link_E, theta4_link) [rad] for arm joints q (5,)."""
        _, d2, d3, t4, _ = (float(v) for v in q)
        a1, a2 = self.robot.arm.linkage_angles(d2, d3)
        return np.array([a2 + a1, -2.0 * a1, -2.0 * a1, t4 + 2.0 * (a2 - a1)])

    def set_arm(self, q, data: mujoco.MjData | None = None) -> None:
        """Set the arm joints (and the consistent passive linkage) in ``data`` (no stepping)."""
        d = data or self.data
        q = np.asarray(q, dtype=float)
        d.qpos[self.arm_qpos] = q[self.arm_qpos_idx]
        d.qpos[self.passive_qpos] = self.passive_from_arm(q)
        d.qpos[self.motor_qpos] = q[self.motor_axis_idx]  # transmissions unwound

    def set_base(self, x: float, y: float, yaw: float, data: mujoco.MjData | None = None) -> None:
        """Set the planar base pose [m, m, rad] and the locks' constants to it."""
        d = data or self.data
        d.qpos[self.base_qpos] = (x, y, yaw)

    def set_floor(self, roll: float = 0.0, pitch: float = 0.0, dz: float = 0.0,
                  data: mujoco.MjData | None = None) -> None:
        """Local floor under the platform: tilt roll, pitch [rad] (platform frame, small angles)
        and height dz [m]. The jack strokes stay; the chassis moves with the floor."""
        d = data or self.data
        strokes = self.axis_positions(d)[8:12].copy()
        px, py = self.lev_positions[:, 0], self.lev_positions[:, 1]
        floor = dz + py * roll - px * pitch  # floor height under each jack
        self.offset[8:12] = self.robot.leveling.stroke_nominal - floor
        self.set_levelling(strokes, d)

    def set_levelling(self, strokes, data: mujoco.MjData | None = None) -> None:
        """Set the chassis joints (z, roll, pitch, warp) so that the jacks have ``strokes`` (4,) [m]."""
        d = data or self.data
        A = self.P[8:12][:, self.chassis_qpos]
        d.qpos[self.chassis_qpos] = np.linalg.solve(A, np.asarray(strokes, dtype=float) - self.offset[8:12])
        self.sync_drive_states(d)

    def sync_drive_states(self, data: mujoco.MjData | None = None) -> None:
        """Set each drive's integrated speed reference to its joint's position (no jump)."""
        d = data or self.data
        d.act[self.act_adr] = self.trn_P @ d.qpos

    def reset_home(self) -> None:
        """Home pose: arm at its home joints, strokes nominal, base at the scene's start, parked."""
        d = self.data
        mujoco.mj_resetData(self.model, d)
        self.set_arm(self.robot.arm.home if self.robot.arm.home is not None else np.zeros(5))
        self.set_base(*self.scene.start)
        self.offset[8:12] = self.robot.leveling.stroke_nominal
        self.set_levelling([self.robot.leveling.stroke_nominal] * 4)
        self.park(True)
        self.sync_drive_states()
        mujoco.mj_forward(self.model, d)

    def park(self, parked: bool) -> None:
        """Park (True: the jacks hold the platform on the floor) or release the planar base.

        Parked is modelled as a very large viscous coupling of the base joints to the floor
        (``MODEL_PARK_DAMPING``, integrated implicitly): the arm's reaction forces move the
        base by their impulse over the damping, i.e. by nothing over a rest-to-rest move, and it
        costs no constraint rows (an equality lock would add three to every step)."""
        self.parked = bool(parked)
        self.model.dof_damping[self.base_dof] = MODEL_PARK_DAMPING if parked else 0.0
        self.data.qvel[self.base_dof] = 0.0

    # ------------------------------------------------------------ poses
    def tool_pose_world(self) -> np.ndarray:
        """(4, 4) tool site pose in the site frame (after the last mj_step / mj_forward)."""
        d = self.data
        T = np.eye(4)
        T[:3, :3] = d.site_xmat[self.site_tool].reshape(3, 3)
        T[:3, 3] = d.site_xpos[self.site_tool]
        return T

    def arm_base_world(self) -> np.ndarray:
        """(4, 4) arm base frame (column body frame at theta1 = 0) in the site frame."""
        d = self.data
        bx, by, bz, byaw = self.robot.platform.arm_base
        Tc = np.eye(4)
        Tc[:3, :3] = d.xmat[self.body_chassis].reshape(3, 3)
        Tc[:3, 3] = d.xpos[self.body_chassis]
        return Tc @ self.robot.platform.arm_base_matrix

    def tool_pose_arm(self) -> np.ndarray:
        """(4, 4) tool pose in the arm base frame (what :meth:`motion.arm.Arm.forward` gives)."""
        return np.linalg.inv(self.arm_base_world()) @ self.tool_pose_world()

    def tool_point_arm(self) -> np.ndarray:
        """(3,) tool point in the arm base frame [m] (cheap: no matrix inverse)."""
        d = self.data
        Rc = d.xmat[self.body_chassis].reshape(3, 3)
        A = self._arm_base
        if A is None:  # the description's property builds the matrix anew on every call
            A = self._arm_base = self.robot.platform.arm_base_matrix
        Rb = Rc @ A[:3, :3]
        tb = d.xpos[self.body_chassis] + Rc @ A[:3, 3]
        return Rb.T @ (d.site_xpos[self.site_tool] - tb)

    def tool_point_arm_xyz(self) -> tuple[float, float, float]:
        """:meth:`tool_point_arm` as three floats [m], in scalar arithmetic: the path sampling
        calls it every few servo ticks, where a dozen tiny numpy calls cost ~4x more.
        p = A^T (Rc^T (site - chassis) - a), with A = Rz(yaw) and a the arm base in the platform."""
        d = self.data
        k = self._arm_base_rz
        if k is None:
            x, y, z, yaw = self.robot.platform.arm_base
            k = self._arm_base_rz = (math.cos(yaw), math.sin(yaw), float(x), float(y), float(z))
        c, s, ax, ay, az = k
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = d.xmat[self.body_chassis].tolist()
        cx, cy, cz = d.xpos[self.body_chassis].tolist()
        sx, sy, sz = d.site_xpos[self.site_tool].tolist()
        wx, wy, wz = sx - cx, sy - cy, sz - cz
        vx = r00 * wx + r10 * wy + r20 * wz - ax
        vy = r01 * wx + r11 * wy + r21 * wz - ay
        vz = r02 * wx + r12 * wy + r22 * wz - az
        return c * vx + s * vy, c * vy - s * vx, vz

    def hand_brick_pose(self) -> np.ndarray:
        """(x, y, z, yaw) of the held brick's centre in the site frame."""
        d = self.data
        R = d.xmat[self.body_hand].reshape(3, 3)
        p = d.xpos[self.body_hand]
        return np.array([p[0], p[1], p[2], math.atan2(R[1, 0], R[0, 0])])



def build_model(robot: Robot, scene: Scene | None = None, **kw) -> SimModel:
    """Generate and compile the MuJoCo model of ``robot`` in ``scene`` (see module docstring)."""
    return SimModel(robot, scene, **kw)
