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
from dataclasses import dataclass, field

import mujoco
import numpy as np

from motion.robot import Robot
from sim.errors import ModelBuildError
from sim.transmission import check_stable, transmissions

log = logging.getLogger(__name__)

# ----------------------------------------------------------------- modelling constants
MODEL_TIMESTEP = 1e-3  # [s] default; the plant uses the description's servo period
MODEL_EQ_SOLREF = (0.002, 1.0)  # closed-chain equalities: time constant 2 dt [s], damping ratio
MODEL_EQ_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)  # stiff: the light link DC carries ~600 N m
MODEL_PARK_DAMPING = 1e8  # [N s/m | N m s/rad] base joints while parked (implicit; see park())
MODEL_WARP_MASS_FRACTION = 0.25  # warp mode of the 4-jack support: modal mass / platform mass
MODEL_WARP_FREQ = 20.0  # [Hz] warp mode (chassis torsion on the jacks) natural frequency
MODEL_WHEEL_MASS_FRACTION = 0.005  # wheel mass as a fraction of the platform mass
MODEL_SMALL_MASS = 1e-3  # [kg] hand brick while empty, virtual bodies
MODEL_BASE_KV_PER_KG = 200.0  # [N s/m per kg] base velocity actuators: 1/tau = 200 1/s
MODEL_HIDDEN_Z = -10.0  # [m] where unused pool boxes wait (below the floor)
MODEL_MAX_BATCHES = 16  # wall meshes before they are merged into one
MODEL_POOL_SIZE = 16  # placed-brick boxes before a flush into a mesh (each costs kinematics per step)
MODEL_JOINT_DAMPING = 0.0  # the drives' speed loops provide the damping
MODEL_HARDSTOP_MARGIN = 0.02  # [rad | m] mechanical stops beyond the description's soft range
#   (the control core's limit switches sit 0.002-0.005 beyond it; homing must reach them)

BRICK_RGBA = (0.72, 0.33, 0.22, 1.0)
PALLET_RGBA = (0.55, 0.42, 0.25, 1.0)

ARM_JOINTS = ("theta1", "d2", "d3", "theta4", "theta5")


def _link_terms(axis: str) -> list[tuple[str, float]]:
    """The arm axis' link-side coordinate as joint terms: its joint, or for theta4 the
    transmission across the linkage ``theta4_link - 2 q(O) - 2 q(E)``."""
    if axis == "theta4":
        return [("theta4_link", 1.0), ("link_O", -2.0), ("link_E", -2.0)]
    return [(axis, 1.0)]
PASSIVE_JOINTS = ("link_O", "link_D", "link_E", "theta4_link")
BASE_JOINTS = ("base_x", "base_y", "base_yaw")
CHASSIS_JOINTS = ("lev_z", "lev_roll", "lev_pitch")


# ----------------------------------------------------------------- scene description
@dataclass
class PalletScene:
    """A pallet: deck footprint (length, width, height) [m] at pose (x, y, yaw) [m, rad], and the
    brick slots: ``slots`` (N, 4) brick centre poses (x, y, z, yaw) in the site frame with their
    brick ``size`` (length, width, height) [m]; ``remaining`` (N,) bool."""

    id: str
    x: float
    y: float
    yaw: float
    deck: tuple[float, float, float]
    slots: np.ndarray
    size: tuple[float, float, float]
    remaining: np.ndarray | None = None

    def __post_init__(self) -> None:
        self.slots = np.asarray(self.slots, dtype=float).reshape(-1, 4)
        if self.remaining is None:
            self.remaining = np.ones(len(self.slots), dtype=bool)


@dataclass
class Scene:
    """What surrounds the robot: reflectors (N, 3) [m], pallets, obstacles
    (polygon [(x, y)], height [m]), floor half-size [m] and the start pose (x, y, yaw)."""

    reflectors: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    pallets: list[PalletScene] = field(default_factory=list)
    obstacles: list[tuple[list[tuple[float, float]], float]] = field(default_factory=list)
    floor_center: tuple[float, float] = (0.0, 0.0)
    floor_half: float = 20.0
    start: tuple[float, float, float] = (0.0, 0.0, 0.0)


# ----------------------------------------------------------------- small geometry helpers
def quat_z(yaw: float) -> np.ndarray:
    """Quaternion (w, x, y, z) of a rotation by yaw [rad] about z."""
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


def _mat_to_quat(R: np.ndarray) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.asarray(R, dtype=float).reshape(9))
    return q


def box_mesh(poses: np.ndarray, sizes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (8N, 3) and faces (12N, 3) of N boxes centred at poses (N, 4) [x, y, z, yaw]
    with full sizes (N, 3) [m] (length along the yawed x)."""
    poses = np.asarray(poses, dtype=float).reshape(-1, 4)
    sizes = np.broadcast_to(np.asarray(sizes, dtype=float), (len(poses), 3))
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    local = corners[None, :, :] * (0.5 * sizes)[:, None, :]  # (N, 8, 3)
    c, s = np.cos(poses[:, 3])[:, None], np.sin(poses[:, 3])[:, None]
    x = c * local[:, :, 0] - s * local[:, :, 1] + poses[:, 0:1]
    y = s * local[:, :, 0] + c * local[:, :, 1] + poses[:, 1:2]
    z = local[:, :, 2] + poses[:, 2:3]
    verts = np.stack([x, y, z], axis=2).reshape(-1, 3)
    fc = (faces[None, :, :] + 8 * np.arange(len(poses))[:, None, None]).reshape(-1, 3)
    return verts, fc


# ----------------------------------------------------------------- the model
class SimModel:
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

    # ------------------------------------------------------------ building
    def _build_spec(self) -> mujoco.MjSpec:
        r = self.robot
        s = mujoco.MjSpec()
        s.modelname = r.name
        s.option.timestep = self.timestep
        s.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        if hasattr(mujoco.mjtDisableBit, "mjDSBL_ISLAND"):  # one kinematic tree: no island search
            s.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_ISLAND)
        s.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST  # implicit drive damping
        s.option.solver = mujoco.mjtSolver.mjSOL_CG  # a few equality rows: CG is the cheapest
        # no warm start: with 4 equality rows CG converges to the tolerance from the smooth
        # acceleration in as few iterations, and skipping the warm-start evaluation makes a
        # step ~8 % cheaper (same figures on garden-wall.json)
        s.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_WARMSTART)
        s.option.jacobian = mujoco.mjtJacobian.mjJAC_DENSE  # small model: dense is faster
        s.compiler.degree = False
        s.visual.global_.offwidth = 1280
        s.visual.global_.offheight = 960
        w = s.worldbody
        sc = self.scene
        cx, cy = sc.floor_center
        w.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, pos=[cx, cy, 0],
                   size=[sc.floor_half, sc.floor_half, 0.1], rgba=[0.8, 0.8, 0.78, 1])
        w.add_light(pos=[cx, cy, 15], dir=[0, 0, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
        for i, (x, y, z) in enumerate(np.asarray(sc.reflectors, dtype=float).reshape(-1, 3)):
            w.add_geom(name=f"reflector_{i}", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                       pos=[x, y, z / 2], size=[0.03, z / 2, 0], rgba=[0.9, 0.9, 0.1, 1])
            w.add_site(name=f"reflector_{i}", pos=[x, y, z], size=[0.02, 0, 0])
        for i, (poly, height) in enumerate(sc.obstacles):
            self._add_prism(s, f"obstacle_{i}", poly, height, (0.4, 0.4, 0.45, 1.0))
        for i, p in enumerate(sc.pallets):
            w.add_geom(name=f"pallet_{i}", type=mujoco.mjtGeom.mjGEOM_BOX,
                       pos=[p.x, p.y, p.deck[2] / 2], quat=quat_z(p.yaw),
                       size=[p.deck[0] / 2, p.deck[1] / 2, p.deck[2] / 2], rgba=PALLET_RGBA)
            self._add_pallet_mesh(s, i)
        for k in range(self.pool_size):
            w.add_geom(name=f"pool_{k}", type=mujoco.mjtGeom.mjGEOM_BOX,
                       pos=[0, 0, MODEL_HIDDEN_Z], size=[0.1, 0.05, 0.03], rgba=BRICK_RGBA)
        for b, _ in enumerate(self.batches):
            self._add_batch_mesh(s, b)
        self._add_robot(s)
        for g in s.geoms:  # laser ray casting sees the static scene only (sim.sensors)
            if g.name == "floor":
                g.group = 3
            elif g.name.startswith("reflector_"):
                g.group = 1
            elif g.parent.name != s.worldbody.name:
                g.group = 2
            else:
                g.group = 0
        return s

    def _add_prism(self, s, name, poly, height, rgba):
        poly = np.asarray(poly, dtype=float).reshape(-1, 2)
        n = len(poly)
        verts = np.concatenate([np.c_[poly, np.zeros(n)], np.c_[poly, np.full(n, height)]])
        s.add_mesh(name=name, uservert=verts.ravel().tolist())  # convex hull of the prism
        s.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                             rgba=list(rgba), mass=0)

    def _add_pallet_mesh(self, s, i):
        p = self.scene.pallets[i]
        name = f"pallet_bricks_{i}"
        keep = p.slots[p.remaining]
        if len(keep) == 0:
            return
        v, f = box_mesh(keep, p.size)
        m = s.add_mesh(name=name, uservert=v.ravel().tolist(), userface=f.ravel().tolist())
        m.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
        s.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                             rgba=list(BRICK_RGBA), mass=0)

    def _add_batch_mesh(self, s, b):
        poses, sizes = self.batches[b]
        v, f = box_mesh(poses, sizes)
        name = f"wall_batch_{b}"
        m = s.add_mesh(name=name, uservert=v.ravel().tolist(), userface=f.ravel().tolist())
        m.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
        s.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                             rgba=list(BRICK_RGBA), mass=0)

    def _add_robot(self, s):
        r = self.robot
        pf, lev, arm = r.platform, r.leveling, r.arm
        J = mujoco.mjtJoint
        G = mujoco.mjtGeom
        x0, y0, yaw0 = self.scene.start
        base = s.worldbody.add_body(name="base", pos=[0, 0, 0])
        base.add_joint(name="base_x", type=J.mjJNT_SLIDE, axis=[1, 0, 0], ref=0.0)
        base.add_joint(name="base_y", type=J.mjJNT_SLIDE, axis=[0, 1, 0])
        base.add_joint(name="base_yaw", type=J.mjJNT_HINGE, axis=[0, 0, 1])
        base.add_geom(type=G.mjGEOM_SPHERE, size=[0.01, 0, 0], mass=MODEL_SMALL_MASS,
                      rgba=[0, 0, 0, 0])
        m_total = pf.mass + sum(l.mass for l in r.arm_links) + r.gripper.mass
        # steering: a virtual axis (the common transmission), inertia from the description's
        # platform is not involved; a small disk keeps it well-conditioned
        steer = base.add_body(name="steering")
        steer.add_joint(name=pf.steering.name, type=J.mjJNT_HINGE, axis=[0, 0, 1],
                        range=[pf.steering.min - MODEL_HARDSTOP_MARGIN, pf.steering.max + MODEL_HARDSTOP_MARGIN], limited=mujoco.mjtLimited.mjLIMITED_TRUE)
        steer.add_geom(type=G.mjGEOM_CYLINDER, size=[0.05, 0.01, 0],
                       mass=MODEL_WHEEL_MASS_FRACTION * pf.mass, rgba=[0.2, 0.2, 0.2, 1])
        wheel_axes = {a.name: a for a in pf.drive_axes}
        for wspec, ax in zip(pf.driven_wheels, pf.drive_axes):
            wb = base.add_body(name=f"wheel_{wspec.name}", pos=[wspec.position[0], wspec.position[1], pf.wheel_radius])
            # the driven wheels carry the vehicle: reflected inertia of half the total mass
            wb.add_joint(name=ax.name, type=J.mjJNT_HINGE, axis=[0, 1, 0],
                         armature=0.5 * m_total * pf.wheel_radius ** 2)
            wb.add_geom(type=G.mjGEOM_CYLINDER, size=[pf.wheel_radius, pf.wheel_width / 2, 0],
                        quat=[math.cos(math.pi / 4), math.sin(math.pi / 4), 0, 0],
                        mass=MODEL_WHEEL_MASS_FRACTION * pf.mass, rgba=[0.1, 0.1, 0.1, 1])
        del wheel_axes
        for wspec in pf.wheels:
            if not wspec.driven:
                base.add_geom(type=G.mjGEOM_CYLINDER, size=[pf.wheel_radius, pf.wheel_width / 2, 0],
                              pos=[wspec.position[0], wspec.position[1], pf.wheel_radius],
                              quat=[math.cos(math.pi / 4), math.sin(math.pi / 4), 0, 0],
                              mass=MODEL_SMALL_MASS, rgba=[0.3, 0.3, 0.3, 1])
        # chassis: height, roll, pitch and the warp mode; the four jacks are tendons over them
        ch = base.add_body(name="chassis", pos=[0, 0, 0])
        ch.add_joint(name="lev_z", type=J.mjJNT_SLIDE, axis=[0, 0, 1])
        ch.add_joint(name="lev_roll", type=J.mjJNT_HINGE, axis=[1, 0, 0])
        ch.add_joint(name="lev_pitch", type=J.mjJNT_HINGE, axis=[0, 1, 0])
        ch.add_geom(name="deck", type=G.mjGEOM_BOX, pos=[0, 0, pf.height - 0.05],
                    size=[pf.length / 2, pf.width / 2, 0.05], rgba=[0.15, 0.35, 0.6, 1], mass=0)
        ch.add_geom(type=G.mjGEOM_BOX, pos=[0, 0, (pf.height - 0.1) / 2 + 0.12],
                    size=[pf.length / 2 - 0.1, pf.width / 2 - 0.1, (pf.height - 0.1 - 0.12) / 2],
                    rgba=[0.2, 0.2, 0.25, 1], mass=0)
        ch.add_site(name="platform", pos=[0, 0, 0])
        ch.add_site(name="laser", pos=list(r.sensors.laser.mount), size=[0.04, 0, 0], rgba=[1, 0, 0, 1])
        for inc in lev.inclinometers:
            ch.add_site(name=inc.name, pos=list(inc.position), size=[0.02, 0, 0])
        ch.mass = pf.mass
        ch.ipos = list(pf.com)
        ch.inertia = list(pf.inertia)
        ch.explicitinertial = True
        warp = ch.add_body(name="chassis_warp")
        warp.add_joint(name="lev_warp", type=J.mjJNT_SLIDE, axis=[0, 0, 1],
                       armature=MODEL_WARP_MASS_FRACTION * pf.mass,
                       stiffness=MODEL_WARP_MASS_FRACTION * pf.mass * (2 * math.pi * MODEL_WARP_FREQ) ** 2,
                       damping=2 * MODEL_WARP_MASS_FRACTION * pf.mass * 2 * math.pi * MODEL_WARP_FREQ)
        warp.mass = MODEL_SMALL_MASS
        warp.inertia = [1e-6] * 3
        warp.explicitinertial = True
        for name, (px, py) in zip(lev.names, lev.positions):
            ch.add_geom(type=G.mjGEOM_CYLINDER, size=[0.04, 0.06, 0], pos=[px, py, 0.06],
                        mass=0, rgba=[0.6, 0.6, 0.6, 1])
        self._add_arm(s, ch)
        # --- equalities: levelling tendons, parallelogram, C closure, wrist transmission, locks
        lim4 = arm.joint_limits[3]
        for name, (px, py), w in zip(lev.names, lev.positions, self._warp_signs()):
            t = s.add_tendon(name=f"lev_{name}")
            t.wrap_joint("lev_z", 1.0)
            t.wrap_joint("lev_roll", float(py))
            t.wrap_joint("lev_pitch", float(-px))
            t.wrap_joint("lev_warp", float(w))
        e = s.add_equality(name="eq_parallelogram", type=mujoco.mjtEq.mjEQ_JOINT,
                           name1="link_D", name2="link_E")
        e.data[:5] = [0, 1, 0, 0, 0]
        e.solref, e.solimp = list(MODEL_EQ_SOLREF), list(MODEL_EQ_SOLIMP)
        e = s.add_equality(name="eq_closure_C", type=mujoco.mjtEq.mjEQ_CONNECT,
                           name1="C_link", name2="C_drive", objtype=mujoco.mjtObj.mjOBJ_SITE)
        e.solref, e.solimp = list(MODEL_EQ_SOLREF), list(MODEL_EQ_SOLIMP)
        t = s.add_tendon(name="theta4")
        t.wrap_joint("theta4_link", 1.0)
        t.wrap_joint("link_O", -2.0)
        t.wrap_joint("link_E", -2.0)
        t.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        t.range = [lim4[0] - MODEL_HARDSTOP_MARGIN, lim4[1] + MODEL_HARDSTOP_MARGIN]
        # --- motor rotors reflected through the gears / screws (armature); a compliant arm axis
        # gets a motor joint of its own, tied to the link side by the transmission's spring,
        # damper and dead band (sim.transmission)
        arm_names = [a.name for a in r.arm_axes]
        for ax in self.axis_specs():
            arm_j = self.reflected_inertia(ax)
            tr = self.transmissions.get(ax.name)
            if tr is not None:
                check_stable(tr, arm_j, self.timestep, arm_names.index(ax.name))
                mb = ch.add_body(name=f"motor_{ax.name}")
                mb.mass = MODEL_SMALL_MASS
                mb.inertia = [1e-6] * 3
                mb.explicitinertial = True
                mb.add_joint(name=f"motor_{ax.name}", axis=[0, 0, 1], armature=arm_j,
                             type=mujoco.mjtJoint.mjJNT_SLIDE if ax.kind == "prismatic"
                             else mujoco.mjtJoint.mjJNT_HINGE)
                t = s.add_tendon(name=f"trans_{ax.name}")
                for jn, c in _link_terms(ax.name):
                    t.wrap_joint(jn, c)
                t.wrap_joint(f"motor_{ax.name}", -1.0)
                t.stiffness = [tr.stiffness, 0.0, 0.0]  # MuJoCo 4: polynomial coefficients, linear only
                t.damping = [tr.damping, 0.0, 0.0]
                t.springlength = [-0.5 * tr.backlash, 0.5 * tr.backlash]
            elif ax.name == "theta4" or ax.name.startswith("lev_"):
                s.tendon(ax.name).armature = arm_j
            else:
                jnt = s.joint(ax.name)
                jnt.armature = jnt.armature + arm_j
        # --- base velocity actuators (traction from the wheels, see sim.plant)
        for j in BASE_JOINTS:
            kv = MODEL_BASE_KV_PER_KG * (m_total if j != "base_yaw" else float(sum(pf.inertia)) / 2)
            a = s.add_actuator(name=f"traction_{j}", target=j, trntype=mujoco.mjtTrn.mjTRN_JOINT)
            a.set_to_velocity(kv=kv)
        # --- drive actuators: the converters' PI speed loops (sim.drives), two actuators per axis:
        # drive_<axis>   P part:  kp (u - qd)             (velocity feedback: implicit in MuJoCo)
        # drivei_<axis>  I part:  ki (integral(u) - q)    (integrator dynamics, act = integral(u))
        # both fed the same (delayed) speed reference u; the joint's (or tendon's) actfrcrange
        # clamps their sum to the torque limit.
        for part in ("P", "I"):
            for name in self.axis_names:
                dr = self.drive_params.get(name)
                a = s.add_actuator(name=f"drive_{name}" if part == "P" else f"drivei_{name}", target=name)
                if name in self.transmissions:
                    a.target = f"motor_{name}"
                a.trntype = (mujoco.mjtTrn.mjTRN_TENDON if self._drive_on_tendon(name)
                             else mujoco.mjtTrn.mjTRN_JOINT)
                a.gaintype = mujoco.mjtGain.mjGAIN_FIXED
                a.biastype = mujoco.mjtBias.mjBIAS_AFFINE
                kp, ki = (dr.kp, dr.ki) if dr is not None else (1e-6, 1e-6)
                if part == "P":
                    a.gainprm[0] = kp
                    a.biasprm[:3] = [0.0, 0.0, -kp]
                else:
                    a.dyntype = mujoco.mjtDyn.mjDYN_INTEGRATOR
                    a.gainprm[0] = ki
                    a.biasprm[:3] = [0.0, -ki, 0.0]
                if dr is not None and dr.delay > 0:
                    a.delay = dr.delay
                    a.nsample = int(math.ceil(dr.delay / self.timestep)) + 2
        for name in self.axis_names:
            dr = self.drive_params.get(name)
            if dr is None:
                continue
            el = (s.tendon(name) if self._drive_on_tendon(name) else
                  s.joint(f"motor_{name}" if name in self.transmissions else name))
            el.actfrclimited = mujoco.mjtLimited.mjLIMITED_TRUE
            el.actfrcrange = [-dr.tau_max, dr.tau_max]

    def _add_arm(self, s, chassis):
        r = self.robot
        arm = r.arm
        J = mujoco.mjtJoint
        G = mujoco.mjtGeom
        links = {l.name: l for l in r.arm_links}
        lim = arm.joint_limits
        bx, by, bz, byaw = r.platform.arm_base
        lt = mujoco.mjtLimited.mjLIMITED_TRUE
        lim = lim + np.array([-MODEL_HARDSTOP_MARGIN, MODEL_HARDSTOP_MARGIN])

        def inertial(body, lname, along=(1.0, 0.0, 0.0)):
            spec = links.get(lname)
            if spec is None:
                body.mass = MODEL_SMALL_MASS
                body.inertia = [1e-5] * 3
            else:
                body.mass = spec.mass
                body.ipos = [spec.com * along[0], spec.com * along[1], spec.com * along[2]]
                body.inertia = list(spec.inertia)
            body.explicitinertial = True

        col = chassis.add_body(name="column", pos=[bx, by, bz], quat=quat_z(byaw))
        col.add_joint(name="theta1", type=J.mjJNT_HINGE, axis=[0, 0, 1], range=list(lim[0]), limited=lt)
        col.add_geom(type=G.mjGEOM_CYLINDER, size=[0.12, arm.pivot_z / 2, 0], pos=[0, 0, arm.pivot_z / 2],
                     rgba=[0.9, 0.55, 0.1, 1], mass=0)
        inertial(col, "column", (0.0, 0.0, 1.0))
        O = [arm.pivot_r, 0.0, arm.pivot_z]
        car = col.add_body(name="carriage", pos=O)
        car.add_joint(name="d2", type=J.mjJNT_SLIDE, axis=[0, 0, 1], range=list(lim[1]), limited=lt)
        car.add_geom(type=G.mjGEOM_BOX, size=[0.05, 0.08, 0.05], rgba=[0.3, 0.3, 0.3, 1], mass=0)
        inertial(car, "slide_d2", (0.0, 0.0, 0.0))
        sl = car.add_body(name="slider")
        sl.add_joint(name="d3", type=J.mjJNT_SLIDE, axis=[1, 0, 0], range=list(lim[2]), limited=lt)
        sl.add_geom(type=G.mjGEOM_BOX, size=[0.03, 0.05, 0.03], rgba=[0.3, 0.3, 0.3, 1], mass=0)
        sl.add_site(name="C_drive")
        inertial(sl, "slide_d3", (0.0, 0.0, 0.0))
        l, L = arm.l, arm.L
        axis_mw = [0, -1, 0]  # positive angle = positive elevation in the arm plane
        oe = col.add_body(name="link_OE", pos=O)
        oe.add_joint(name="link_O", type=J.mjJNT_HINGE, axis=axis_mw)
        oe.add_geom(type=G.mjGEOM_CAPSULE, fromto=[0, 0, 0, l + L, 0, 0], size=[0.03, 0, 0],
                    rgba=[0.95, 0.6, 0.1, 1], mass=0)
        inertial(oe, "link_OE")
        dc = oe.add_body(name="link_DC", pos=[l, 0, 0])
        dc.add_joint(name="link_D", type=J.mjJNT_HINGE, axis=axis_mw)
        dc.add_geom(type=G.mjGEOM_CAPSULE, fromto=[0, 0, 0, l, 0, 0], size=[0.025, 0, 0],
                    rgba=[0.95, 0.6, 0.1, 1], mass=0)
        dc.add_site(name="C_link", pos=[l, 0, 0])
        # link CF (parallel to DE) rides with DC for its mass; it is the joint equality D = E
        inertial(dc, "link_DC")
        eg = oe.add_body(name="link_EG", pos=[l + L, 0, 0])
        eg.add_joint(name="link_E", type=J.mjJNT_HINGE, axis=axis_mw)
        eg.add_geom(type=G.mjGEOM_CAPSULE, fromto=[0, 0, 0, l + L, 0, 0], size=[0.03, 0, 0],
                    rgba=[0.95, 0.6, 0.1, 1], mass=0)
        inertial(eg, "link_EG")
        cf = links.get("link_CF")
        if cf is not None and "link_EG" in links:  # CF's mass lumped on EG at F (EF = l)
            me = links["link_EG"]
            mt = me.mass + cf.mass
            eg.mass = mt
            eg.ipos = [(me.mass * me.com + cf.mass * l) / mt, 0, 0]
            eg.inertia = [me.inertia[0] + cf.inertia[0], me.inertia[1] + cf.inertia[1],
                          me.inertia[2] + cf.inertia[2]]
        # the pitch joint sits on link EG; the pitch motor drives it through a transmission
        # across the linkage, so the axis theta4 is the tendon theta4_link - 2 q(O) - 2 q(E)
        wr = eg.add_body(name="wrist", pos=[l + L, 0, 0])
        wr.add_joint(name="theta4_link", type=J.mjJNT_HINGE, axis=[0, 1, 0])
        wr.add_geom(type=G.mjGEOM_CAPSULE, fromto=[0, 0, 0, arm.wrist_d, 0, 0], size=[0.04, 0, 0],
                    rgba=[0.3, 0.3, 0.35, 1], mass=0)
        inertial(wr, "wrist_pitch")
        fl = wr.add_body(name="flange", pos=[arm.wrist_d, 0, 0], quat=[0, 1, 0, 0])  # Rx(pi)
        fl.add_joint(name="theta5", type=J.mjJNT_HINGE, axis=[1, 0, 0], range=list(lim[4]), limited=lt)
        inertial(fl, "wrist_roll")
        g, ts, ta = arm.tool_offset
        gr = fl.add_body(name="gripper")
        gr.mass = r.gripper.mass
        gr.ipos = [0.5 * g, 0, 0]
        gr.inertia = [0.05, 0.05, 0.05]
        gr.explicitinertial = True
        fw = r.gripper.finger_length
        gr.add_geom(type=G.mjGEOM_BOX, size=[0.02, 0.06, 0.15], pos=[max(g - fw, 0.02), 0, 0],
                    rgba=[0.25, 0.25, 0.25, 1], mass=0)
        for side in (-1, 1):
            gr.add_geom(name=f"jaw_{'ab'[side > 0]}", type=G.mjGEOM_BOX, size=[fw / 2, 0.08, 0.01],
                        pos=[g - fw / 2, 0, side * 0.06], rgba=[0.25, 0.25, 0.25, 1], mass=0)
        gr.add_site(name="tool", pos=[g, ts, ta], size=[0.01, 0, 0], rgba=[0, 1, 0, 1])
        from motion.arm import BRICK_FROM_TOOL
        hb = gr.add_body(name="hand_brick", pos=[g, ts, ta], quat=_mat_to_quat(BRICK_FROM_TOOL[:3, :3]))
        hb.mass = MODEL_SMALL_MASS
        hb.inertia = [1e-6] * 3
        hb.explicitinertial = True
        hb.add_geom(name="hand_brick", type=G.mjGEOM_BOX, size=[0.1075, 0.05125, 0.0325],
                    rgba=[BRICK_RGBA[0], BRICK_RGBA[1], BRICK_RGBA[2], 0.0], mass=0)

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

    # ------------------------------------------------------------ grasp / release
    def grasp(self, brick_pose_world, size, mass: float) -> None:
        """Attach a brick at its current world pose (x, y, z, yaw) under the gripper."""
        m, d = self.model, self.data
        x, y, z, yaw = (float(v) for v in brick_pose_world)
        Tb = np.eye(4)
        Tb[:3, :3] = np.array([[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]])
        Tb[:3, 3] = (x, y, z)
        Tg = np.eye(4)
        Tg[:3, :3] = d.xmat[self.body_gripper].reshape(3, 3)
        Tg[:3, 3] = d.xpos[self.body_gripper]
        rel = np.linalg.inv(Tg) @ Tb
        m.body_pos[self.body_hand] = rel[:3, 3]
        m.body_quat[self.body_hand] = _mat_to_quat(rel[:3, :3])
        lx, wy, hz = size
        m.body_mass[self.body_hand] = mass
        m.body_inertia[self.body_hand] = (mass / 12 * (wy ** 2 + hz ** 2), mass / 12 * (lx ** 2 + hz ** 2),
                                          mass / 12 * (lx ** 2 + wy ** 2))
        m.geom_size[self.geom_hand] = (lx / 2, wy / 2, hz / 2)
        m.geom_rgba[self.geom_hand, 3] = 1.0

    def release(self) -> np.ndarray:
        """Let go of the held brick; returns its world pose (x, y, z, yaw) at release."""
        m = self.model
        pose = self.hand_brick_pose()
        m.body_mass[self.body_hand] = MODEL_SMALL_MASS
        m.body_inertia[self.body_hand] = (1e-6, 1e-6, 1e-6)
        m.geom_rgba[self.geom_hand, 3] = 0.0
        return pose

    # ------------------------------------------------------------ the growing wall
    def place_static(self, pose, size) -> None:
        """Add a placed brick (pose (x, y, z, yaw) [m, rad], full size (3,) [m]) as static geometry."""
        if len(self.pool) >= self.pool_size:
            self.flush()
        k = len(self.pool)
        self.pool.append((np.asarray(pose, dtype=float).copy(), np.asarray(size, dtype=float).copy()))
        g = self.geom_pool[k]
        m = self.model
        m.geom_pos[g] = pose[:3]
        m.geom_quat[g] = quat_z(float(pose[3]))
        m.geom_size[g] = 0.5 * np.asarray(size, dtype=float)

    def take_from_pallet(self, pallet_index: int, slot: int) -> None:
        """Mark a pallet slot empty (its mesh is rebuilt at the next flush)."""
        self.scene.pallets[pallet_index].remaining[slot] = False
        self._pallet_dirty.add(pallet_index)

    def flush(self) -> None:
        """Merge the pool of placed bricks into one static mesh, rebuild emptied pallets'
        meshes, and recompile (state kept). Per-step cost then stays flat as the wall grows."""
        if not self.pool and not self._pallet_dirty:
            return
        if self.pool:
            poses = np.array([p for p, _ in self.pool])
            sizes = np.array([s for _, s in self.pool])
            self.batches.append((poses, sizes))
            self.pool = []
            if len(self.batches) > MODEL_MAX_BATCHES:  # merge: the geom count stays bounded
                self.batches = [(np.concatenate([p for p, _ in self.batches]),
                                 np.concatenate([z for _, z in self.batches]))]
        self._pallet_dirty.clear()
        self.recompile()

    def recompile(self) -> None:
        """Rebuild the spec (scene, wall batches, drives) and recompile, keeping the state."""
        old_m, old_d = self.model, self.data
        keep_eq = old_m.eq_data.copy()
        hand = (old_m.body_pos[self.body_hand].copy(), old_m.body_quat[self.body_hand].copy(),
                old_m.body_mass[self.body_hand].copy(), old_m.body_inertia[self.body_hand].copy(),
                old_m.geom_size[self.geom_hand].copy(), old_m.geom_rgba[self.geom_hand].copy())
        try:
            self.spec = self._build_spec()
            m = self.spec.compile()
        except Exception as exc:
            raise ModelBuildError(f"MuJoCo model could not be recompiled: {exc}") from exc
        self.model = m
        self._index()
        new = mujoco.MjData(m)
        new.qpos[:] = old_d.qpos
        new.qvel[:] = old_d.qvel
        new.act[:] = old_d.act
        new.ctrl[:] = old_d.ctrl
        new.time = old_d.time
        new.eq_active[:] = old_d.eq_active
        new.qacc_warmstart[:] = old_d.qacc_warmstart
        m.eq_data[:] = keep_eq
        m.dof_damping[self.base_dof] = MODEL_PARK_DAMPING if getattr(self, "parked", True) else 0.0
        (m.body_pos[self.body_hand], m.body_quat[self.body_hand], m.body_mass[self.body_hand],
         m.body_inertia[self.body_hand], m.geom_size[self.geom_hand], m.geom_rgba[self.geom_hand]) = hand
        self._copy_delays(old_d, new)
        k = len(self.pool)
        for i, (pose, size) in enumerate(self.pool):
            g = self.geom_pool[i]
            m.geom_pos[g] = pose[:3]
            m.geom_quat[g] = quat_z(float(pose[3]))
            m.geom_size[g] = 0.5 * size
        del k
        self.data = new
        self.recompiles += 1
        mujoco.mj_forward(m, new)
        for cb in list(self.on_recompile):
            cb(self)

    def _copy_delays(self, old: mujoco.MjData, new: mujoco.MjData) -> None:
        if hasattr(old, "history") and hasattr(new, "history") and old.history.shape == new.history.shape:
            new.history[:] = old.history

    @property
    def placed_count(self) -> int:
        return sum(len(p) for p, _ in self.batches) + len(self.pool)


def build_model(robot: Robot, scene: Scene | None = None, **kw) -> SimModel:
    """Generate and compile the MuJoCo model of ``robot`` in ``scene`` (see module docstring)."""
    return SimModel(robot, scene, **kw)
