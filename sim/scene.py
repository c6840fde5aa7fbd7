"""What surrounds the robot in the MuJoCo model: the scene description (pallets with their
brick slots, reflectors, obstacles, the floor) and the small geometry helpers the model builds
it with (box meshes of bricks, yaw quaternions). Units: m, rad; site frame."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

BRICK_RGBA = (0.72, 0.33, 0.22, 1.0)
PALLET_RGBA = (0.55, 0.42, 0.25, 1.0)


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
    (polygon [(x, y)], height [m] above the floor), floor half-size [m], the start pose (x, y,
    yaw) and the floor's level ``floor_z`` [m] (site frame)."""

    reflectors: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    pallets: list[PalletScene] = field(default_factory=list)
    obstacles: list[tuple[list[tuple[float, float]], float]] = field(default_factory=list)
    floor_center: tuple[float, float] = (0.0, 0.0)
    floor_half: float = 20.0
    start: tuple[float, float, float] = (0.0, 0.0, 0.0)
    floor_z: float = 0.0  # [m] the floor's level (an upper storey's slab; the robot stands on it)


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
