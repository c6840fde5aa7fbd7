"""PNG frames of the build with MuJoCo's offscreen renderer.

Needs an OpenGL backend: ``MUJOCO_GL=osmesa`` (Debian's ``libosmesa6`` + PyOpenGL) or ``egl``,
set before ``mujoco`` is first imported (the CLI does it). :func:`gl_available` says whether
one can be used; without one the CLI says so and carries on.
"""
from __future__ import annotations

import ctypes.util
import logging
import os
from pathlib import Path

log = logging.getLogger(__name__)


def prepare_backend() -> str | None:
    """Choose a headless GL backend before mujoco is imported; returns its name or None."""
    gl = os.environ.get("MUJOCO_GL")
    if gl:
        return gl
    if ctypes.util.find_library("OSMesa"):
        os.environ["MUJOCO_GL"] = "osmesa"
        os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
        return "osmesa"
    if ctypes.util.find_library("EGL"):
        os.environ["MUJOCO_GL"] = "egl"
        return "egl"
    return None


def gl_available() -> tuple[bool, str]:
    """(usable, reason): try to make a tiny renderer."""
    backend = prepare_backend()
    if backend is None:
        return False, "no OpenGL backend (install libosmesa6 and set MUJOCO_GL=osmesa, or use EGL)"
    try:
        import mujoco

        m = mujoco.MjModel.from_xml_string("<mujoco><worldbody><geom size='.1'/></worldbody></mujoco>")
        r = mujoco.Renderer(m, 32, 32)
        r.close()
        return True, backend
    except Exception as exc:  # any GL failure means: no rendering here
        return False, f"{backend}: {exc}"


class FrameWriter:
    """Writes frames ``frame_0000.png``... of a :class:`sim.model.SimModel` into ``out_dir``."""

    def __init__(self, out_dir: Path, size: tuple[int, int] = (480, 640)) -> None:
        self.out_dir = Path(out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self.size = size
        self._renderer = None
        self._model = None
        self.count = 0
        self.paths: list[Path] = []

    def __call__(self, sim, label: str = "") -> Path:
        import mujoco
        import matplotlib.image as mpimg

        if self._renderer is None or self._model is not sim.model:
            self.close()
            self._renderer = mujoco.Renderer(sim.model, self.size[0], self.size[1])
            self._model = sim.model
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        base = sim.data.qpos[sim.base_qpos]
        cam.lookat[:] = (base[0], base[1], 0.8)
        cam.distance, cam.azimuth, cam.elevation = 6.0, 225.0, -25.0
        self._renderer.update_scene(sim.data, cam)
        img = self._renderer.render()
        p = self.out_dir / f"frame_{self.count:04d}.png"
        mpimg.imsave(p, img)
        self.count += 1
        self.paths.append(p)
        return p

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
