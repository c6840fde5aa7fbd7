r"""The robot description as URDF, for ROS tools (RViz, robot_state_publisher, MoveIt).

Everything is read from :class:`motion.robot.Robot` (``data/robots/construction-robot.yaml``);
nothing repeats its numbers. Units are the URDF's: m, rad, kg, kg m^2.

URDF describes trees; the arm's pantograph is a closed chain whose linkage angles are
*nonlinear* functions of the two linear drives (``alpha1 = acos(|OC| / 2l)``,
``alpha2 = atan2(d2, d3)``, :mod:`motion.arm`), so URDF's ``<mimic>`` (a linear map of one
joint) cannot close it. The export is the **open-tree equivalent** the MuJoCo model uses
(:mod:`sim.model`) with the loop-closing constraints dropped and the passive joints listed as
plain joints whose positions :func:`urdf_joint_positions` computes from the five axes::

    base_link   platform frame (footprint centre on the floor, x forward, z up)
     +- wheel_*          fixed: the four omni wheels (cylinders)
     +- arm_base         fixed at platform.arm_base (x, y, z, yaw): the arm base frame {0}
         +- column       theta1   revolute z
             +- carriage d2       prismatic z   (origin at the pivot O)
             |   +- slider d3     prismatic u   (its origin is the linkage input point C)
             +- link_OE  link_O   revolute -w at O   passive:  alpha2 + alpha1
                 +- link_DC link_D revolute -w at D  passive:  -2 alpha1   (DC, then CF's mass)
                 +- link_EG link_E revolute -w at E  passive:  -2 alpha1
                     +- wrist_coupling  wrist_coupling revolute +w at G  passive: 2 alpha2 - 2 alpha1
                         +- wrist_pitch  theta4 revolute +w at G
                             +- wrist_roll  theta5 revolute n at H (frame turned Rx(pi))
                                 +- gripper   fixed
                                     +- tool  fixed at (g, t_s, t_a): the tool point P, whose
                                              frame is motion.arm's tool frame [n, s, a]

(``u`` radial, ``w`` tangential, as in :mod:`motion.arm`; the elevation joints turn about -w so
that a positive angle lifts the link.) The actuated joints carry the description's names,
ranges, velocity limits and drive efforts; the passive ones are ``type="revolute"`` with the
range their formula spans over the d2/d3 box, so a JointState with all ten joint values (what
:func:`urdf_joint_positions` returns, in :data:`URDF_JOINTS` order) poses every link exactly
where the real linkage is. The tool link's pose in ``arm_base`` equals
:meth:`motion.arm.Arm.forward` (checked by ``tests/motion/test_export_urdf.py`` with yourdfpy).

Inertias: each link's mass, centre of mass along the link and diagonal inertia about the COM
come from ``arm.links`` (the link frame's x runs along the link, as the description states
them); the column's and the slides' COM lie along z (as in :mod:`sim.model`); link CF's mass is
lumped on link EG at F. Geometry is primitives (boxes, cylinders), no meshes. The levelling
jacks and the steering are not exported (the platform is the rigid ``base_link``).
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np

from motion.robot import Robot

ACTIVE_JOINTS = ("theta1", "d2", "d3", "theta4", "theta5")
PASSIVE_JOINTS = ("link_O", "link_D", "link_E", "wrist_coupling")
URDF_JOINTS = ("theta1", "d2", "d3", "link_O", "link_D", "link_E", "wrist_coupling", "theta4", "theta5")
TOOL_LINK = "tool"
ARM_BASE_LINK = "arm_base"
BASE_LINK = "base_link"

_SMALL_MASS = 1e-3  # [kg] links the description gives no mass (virtual links); URDF wants > 0
_SMALL_INERTIA = 1e-6  # [kg m^2]
_GRIPPER_INERTIA = 0.05  # [kg m^2] the gripper's inertia about its COM (as sim.model assumes)


def passive_angles(arm, d2, d3) -> np.ndarray:
    """The passive joints' positions (..., 4) [rad] in :data:`PASSIVE_JOINTS` order for the
    linear drives d2, d3 [m] (scalars or arrays)."""
    d2 = np.asarray(d2, dtype=float)
    d3 = np.asarray(d3, dtype=float)
    a1 = np.arccos(np.minimum(np.hypot(d2, d3) / (2.0 * arm.l), 1.0))
    a2 = np.arctan2(d2, d3)
    return np.stack([a2 + a1, -2.0 * a1, -2.0 * a1, 2.0 * a2 - 2.0 * a1], axis=-1)


def urdf_joint_positions(arm, q) -> np.ndarray:
    """All URDF joint positions (..., 9) in :data:`URDF_JOINTS` order for arm joints q (..., 5)
    [rad, m, m, rad, rad]: the five axes plus the passive linkage joints."""
    q = np.asarray(q, dtype=float)
    p = passive_angles(arm, q[..., 1], q[..., 2])
    return np.concatenate([q[..., :3], p, q[..., 3:5]], axis=-1)


def _f(v: float) -> str:
    return f"{float(v):.12g}"


def _vec(v) -> str:
    return " ".join(_f(x) for x in v)


def _origin(el: ET.Element, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> None:
    ET.SubElement(el, "origin", xyz=_vec(xyz), rpy=_vec(rpy))


def _inertial(link: ET.Element, mass: float, com, inertia) -> None:
    i = ET.SubElement(link, "inertial")
    _origin(i, com)
    ET.SubElement(i, "mass", value=_f(mass))
    ixx, iyy, izz = inertia
    ET.SubElement(i, "inertia", ixx=_f(ixx), ixy="0", ixz="0", iyy=_f(iyy), iyz="0", izz=_f(izz))


def _geometry(parent: ET.Element, tag: str, shape: str, origin=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0),
              material: str | None = None, **attrs) -> None:
    for kind in ("visual", "collision") if tag == "both" else (tag,):
        v = ET.SubElement(parent, kind)
        _origin(v, origin, rpy)
        g = ET.SubElement(v, "geometry")
        ET.SubElement(g, shape, **{k: _vec(x) if isinstance(x, (tuple, list)) else _f(x) for k, x in attrs.items()})
        if kind == "visual" and material:
            ET.SubElement(v, "material", name=material)


def _rod(link: ET.Element, length: float, radius: float, material: str) -> None:
    """A cylinder along the link frame's x from 0 to ``length`` [m]."""
    _geometry(link, "both", "cylinder", origin=(length / 2, 0, 0), rpy=(0, math.pi / 2, 0),
              material=material, radius=radius, length=length)


def _joint(robot_el, name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, limit=None):
    j = ET.SubElement(robot_el, "joint", name=name, type=kind)
    _origin(j, xyz, rpy)
    ET.SubElement(j, "parent", link=parent)
    ET.SubElement(j, "child", link=child)
    if axis is not None:
        ET.SubElement(j, "axis", xyz=_vec(axis))
    if limit is not None:
        lo, hi, effort, vel = limit
        ET.SubElement(j, "limit", lower=_f(lo), upper=_f(hi), effort=_f(effort), velocity=_f(vel))
    return j


def _passive_ranges(arm) -> np.ndarray:
    """(4, 2) [rad] range of each passive joint over the d2/d3 box (sampled densely; the
    formulas are smooth and monotone along the box edges, so a grid bounds them)."""
    d2 = np.linspace(*arm.joint_limits[1], 61)
    d3 = np.linspace(*arm.joint_limits[2], 61)
    P = passive_angles(arm, *np.meshgrid(d2, d3)).reshape(-1, 4)
    margin = 1e-3
    return np.c_[P.min(axis=0) - margin, P.max(axis=0) + margin]


def _effort(robot: Robot, axis) -> float:
    """Force/torque limit at the joint [N | N m]: the axis' drive preset's motor ``torque_limit``
    times the gear ratio (revolute) or 2 pi / lead (ball screw); 0 (unknown) without one."""
    raw = (robot.raw.get("drives") or {}).get(axis.drive) or {}
    tau = raw.get("torque_limit")
    if not isinstance(tau, (int, float)):
        return 0.0
    enc = axis.encoder
    ratio = 2.0 * math.pi / enc.lead if enc.lead is not None else float(enc.gear_ratio or 1.0)
    return float(tau) * ratio


def robot_urdf(robot: Robot) -> str:
    """The URDF document (a string) of ``robot``: see the module docstring for the tree."""
    arm, pl = robot.arm, robot.platform
    links = {lk.name: lk for lk in robot.arm_links}
    r = ET.Element("robot", name=robot.name)
    for name, rgba in (("orange", (0.95, 0.6, 0.1, 1)), ("grey", (0.3, 0.3, 0.33, 1)),
                       ("dark", (0.15, 0.15, 0.15, 1))):
        m = ET.SubElement(r, "material", name=name)
        ET.SubElement(m, "color", rgba=_vec(rgba))

    def link(name, spec_name=None, along=(1.0, 0.0, 0.0), mass=None, com=None, inertia=None):
        el = ET.SubElement(r, "link", name=name)
        spec = links.get(spec_name) if spec_name else None
        if spec is not None:
            _inertial(el, spec.mass, tuple(spec.com * a for a in along), spec.inertia)
        elif mass is not None:
            _inertial(el, mass, com, inertia)
        else:
            _inertial(el, _SMALL_MASS, (0, 0, 0), (_SMALL_INERTIA,) * 3)
        return el

    # ---------------------------------------------------------------- platform
    base = link(BASE_LINK, mass=pl.mass, com=pl.com, inertia=pl.inertia)
    _geometry(base, "both", "box", origin=(0, 0, pl.height / 2 + pl.wheel_radius / 2), material="grey",
              size=(pl.length, pl.width, max(pl.height - pl.wheel_radius, 0.05)))
    wheel_mass = 0.005 * pl.mass  # as sim.model's MODEL_WHEEL_MASS_FRACTION
    rw, ww = pl.wheel_radius, pl.wheel_width
    iw_axle, iw_d = 0.5 * wheel_mass * rw ** 2, wheel_mass * (3 * rw ** 2 + ww ** 2) / 12
    for wh in pl.wheels:
        wl = link(f"wheel_{wh.name}", mass=wheel_mass, com=(0, 0, 0), inertia=(iw_d, iw_axle, iw_d))
        _geometry(wl, "both", "cylinder", rpy=(math.pi / 2, 0, 0), material="dark", radius=rw, length=ww)
        _joint(r, f"wheel_{wh.name}_mount", "fixed", BASE_LINK, f"wheel_{wh.name}", (wh.position[0], wh.position[1], rw))
    bx, by, bz, byaw = pl.arm_base
    link(ARM_BASE_LINK)
    _joint(r, "arm_mount", "fixed", BASE_LINK, ARM_BASE_LINK, (bx, by, bz), (0, 0, byaw))

    # ---------------------------------------------------------------- arm
    axes = {a.name: a for a in robot.arm_axes}
    lim = arm.joint_limits

    def alimit(i):
        ax = axes[ACTIVE_JOINTS[i]]
        return lim[i, 0], lim[i, 1], _effort(robot, ax), ax.v_max

    col = link("column", "column", along=(0, 0, 1))
    _geometry(col, "both", "cylinder", origin=(0, 0, arm.pivot_z / 2), material="orange", radius=0.12,
              length=arm.pivot_z)
    _joint(r, "theta1", "revolute", ARM_BASE_LINK, "column", axis=(0, 0, 1), limit=alimit(0))
    O = (arm.pivot_r, 0.0, arm.pivot_z)
    car = link("carriage", "slide_d2", along=(0, 0, 0))
    _geometry(car, "visual", "box", material="grey", size=(0.1, 0.16, 0.1))
    _joint(r, "d2", "prismatic", "column", "carriage", O, axis=(0, 0, 1), limit=alimit(1))
    sl = link("slider", "slide_d3", along=(0, 0, 0))
    _geometry(sl, "visual", "box", material="grey", size=(0.06, 0.1, 0.06))
    _joint(r, "d3", "prismatic", "carriage", "slider", axis=(1, 0, 0), limit=alimit(2))

    l, L = arm.l, arm.L
    pr = _passive_ranges(arm)
    pv = 10.0  # [rad/s] passive joints: no drive of their own; a generous bound for tools
    mw, pw = (0, -1, 0), (0, 1, 0)
    oe = link("link_OE", "link_OE")
    _rod(oe, l + L, 0.03, "orange")
    _joint(r, "link_O", "revolute", "column", "link_OE", O, axis=mw, limit=(*pr[0], 0, pv))
    dc = link("link_DC", "link_DC")
    _rod(dc, l, 0.025, "orange")
    _joint(r, "link_D", "revolute", "link_OE", "link_DC", (l, 0, 0), axis=mw, limit=(*pr[1], 0, pv))
    me, cf = links.get("link_EG"), links.get("link_CF")
    if me is not None and cf is not None:  # CF's mass lumped on EG at F (|EF| = l), as sim.model does
        mt = me.mass + cf.mass
        eg = link("link_EG", mass=mt, com=((me.mass * me.com + cf.mass * l) / mt, 0, 0),
                  inertia=tuple(a + b for a, b in zip(me.inertia, cf.inertia)))
    else:
        eg = link("link_EG", "link_EG")
    _rod(eg, l + L, 0.03, "orange")
    _joint(r, "link_E", "revolute", "link_OE", "link_EG", (l + L, 0, 0), axis=mw, limit=(*pr[2], 0, pv))
    link("wrist_coupling")
    _joint(r, "wrist_coupling", "revolute", "link_EG", "wrist_coupling", (l + L, 0, 0), axis=pw,
           limit=(*pr[3], 0, pv))
    wr = link("wrist_pitch", "wrist_pitch")
    _rod(wr, max(arm.wrist_d, 1e-3), 0.04, "grey")
    _joint(r, "theta4", "revolute", "wrist_coupling", "wrist_pitch", axis=pw, limit=alimit(3))
    link("wrist_roll", "wrist_roll")
    _joint(r, "theta5", "revolute", "wrist_pitch", "wrist_roll", (arm.wrist_d, 0, 0), (math.pi, 0, 0),
           axis=(1, 0, 0), limit=alimit(4))
    g, ts, ta = arm.tool_offset
    gp = robot.gripper
    gr = link("gripper", mass=gp.mass, com=(0.5 * g, 0, 0), inertia=(_GRIPPER_INERTIA,) * 3)
    fw = gp.finger_length
    _geometry(gr, "both", "box", origin=(max(g - fw, 0.02), 0, 0), material="dark", size=(0.04, 0.12, 0.3))
    for side in (-1, 1):
        _geometry(gr, "visual", "box", origin=(g - fw / 2, 0, side * 0.06), material="dark", size=(fw, 0.16, 0.02))
    _joint(r, "gripper_mount", "fixed", "wrist_roll", "gripper")
    link(TOOL_LINK)
    _joint(r, "tool_point", "fixed", "gripper", TOOL_LINK, (g, ts, ta))

    ET.indent(r, space="  ")
    head = ("<?xml version=\"1.0\"?>\n"
            f"<!-- {robot.name}: generated by wallbuilder (motion/export_urdf.py) from the robot description. "
            "Open-tree equivalent of the pantograph: the passive joints link_O, link_D, link_E, "
            "wrist_coupling are functions of d2, d3 (motion.export_urdf.urdf_joint_positions). -->\n")
    return head + ET.tostring(r, encoding="unicode") + "\n"
