"""The MuJoCo model's own modelling constants (choices of the simulation, not of the robot
description: solver settings, masses the description does not list) and the joint names the
model's parts share. :mod:`sim.model` re-exports them."""
from __future__ import annotations

__all__ = ['MODEL_TIMESTEP', 'MODEL_EQ_SOLREF', 'MODEL_EQ_SOLIMP', 'MODEL_PARK_DAMPING', 'MODEL_WARP_MASS_FRACTION', 'MODEL_WARP_FREQ', 'MODEL_WHEEL_MASS_FRACTION', 'MODEL_SMALL_MASS', 'MODEL_BASE_KV_PER_KG', 'MODEL_HIDDEN_Z', 'MODEL_MAX_BATCHES', 'MODEL_POOL_SIZE', 'MODEL_JOINT_DAMPING', 'MODEL_HARDSTOP_MARGIN', 'ARM_JOINTS', 'PASSIVE_JOINTS', 'BASE_JOINTS', 'CHASSIS_JOINTS']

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
