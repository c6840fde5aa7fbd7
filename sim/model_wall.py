"""The held brick and the growing wall in the MuJoCo model: grasp and release (the hand body
takes the brick's mass and size), placed bricks as static geometry (a pool of boxes flushed
into merged meshes, so the per-step cost stays flat as the wall grows), emptied pallet slots,
and the recompile that keeps the state. A mixin of :class:`sim.model.SimModel`. Units: m, kg,
rad; site frame.
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from sim.errors import ModelBuildError
from sim.model_constants import MODEL_MAX_BATCHES, MODEL_PARK_DAMPING, MODEL_SMALL_MASS
from sim.scene import _mat_to_quat, quat_z


class HandAndWall:
    """Grasp / release and the placed wall of :class:`sim.model.SimModel`."""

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
