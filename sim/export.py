"""The robot's MuJoCo model as a standalone MJCF document (for MuJoCo's viewer, other simulators).

It is the model :mod:`sim.model` builds from the robot description (same tree, closed
pantograph as equality constraints, drives as actuators, the axis theta4 as a tendon), in an
empty scene: the floor, no reflectors, pallets or placed-brick pool. ``mujoco.MjSpec.to_xml``
writes it, so nothing is repeated here; loading it with ``mujoco.MjModel.from_xml_string`` gives
the same kinematics as the simulation (``tests/sim/test_export.py``). Units are MuJoCo's SI
(m, rad, kg, s); angles in the file are radians (``<compiler angle="radian">``).

MuJoCo 4.2's ``to_xml`` leaves out the explicit ``<inertial>`` of bodies that carry no geom of
their own mass (the virtual base, steering, wheel and warp bodies, the hand brick), which then
fail to load ("mass and inertia of moving bodies must be larger than mjMINVAL");
:func:`robot_mjcf` writes those elements back from the spec.
"""
from __future__ import annotations

import logging
import math
import xml.etree.ElementTree as ET

from motion.robot import Robot
from sim.model import Scene, build_model

log = logging.getLogger(__name__)


def _g(v) -> str:
    return " ".join(f"{float(x):.12g}" for x in v)


def robot_mjcf(robot: Robot) -> str:
    """The MJCF document (a string) of ``robot`` alone on a floor."""
    sm = build_model(robot, Scene(), pool_size=0)
    root = ET.fromstring(sm.spec.to_xml())
    written = {b.get("name"): b for b in root.iter("body")}
    restored = 0
    for body in sm.spec.bodies:
        el = written.get(body.name)
        if el is None or not body.explicitinertial or el.find("inertial") is not None:
            continue
        ipos = [v if math.isfinite(v) else 0.0 for v in body.ipos]  # NaN: unset, the body origin
        iquat = list(body.iquat) if all(math.isfinite(v) for v in body.iquat) else [1.0, 0.0, 0.0, 0.0]
        inert = ET.Element("inertial", pos=_g(ipos), quat=_g(iquat), mass=_g([body.mass]),
                           diaginertia=_g(body.inertia))
        el.insert(0, inert)
        restored += 1
    log.debug("MJCF export: %d body inertials written back", restored)
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"
