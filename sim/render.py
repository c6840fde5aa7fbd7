"""PNG frames of the build with MuJoCo's offscreen renderer.

Needs an OpenGL backend: ``MUJOCO_GL=osmesa`` (Debian's ``libosmesa6`` + PyOpenGL) or ``egl``,
set before ``mujoco`` is first imported in the process (MuJoCo picks its GL context class at
import): :func:`prepare_backend` does that (the CLI calls it through :func:`gl_available`, the
job worker processes call it at start-up). ``MUJOCO_GL=disable`` (MuJoCo's own switch) turns
rendering off. :func:`gl_available` says whether a renderer can be made in this process;
without one the callers say so and carry on.
"""
from __future__ import annotations

import ctypes.util
import io
import logging
import math
import os
import sys
from pathlib import Path

log = logging.getLogger(__name__)

HEADLESS = ("osmesa", "egl")
DISABLED = ("disable", "disabled", "off", "false", "0")  # MuJoCo's values for "no GL"
# gl_available's answer once mujoco is imported: its GL context class is fixed from then, so
# one probe (~0.2 s for OSMesa) serves every later job of the process
_probe: dict[str, tuple[bool, str]] = {}


def prepare_backend() -> str | None:
    """Choose a headless GL backend before mujoco is imported; returns its name or None.

    An explicit ``MUJOCO_GL`` is kept (None when it disables GL). Otherwise OSMesa, then EGL,
    whichever library is there. Setting it once mujoco is imported changes nothing.
    """
    gl = os.environ.get("MUJOCO_GL", "").strip().lower()
    if gl:
        return None if gl in DISABLED else gl
    if ctypes.util.find_library("OSMesa"):
        os.environ["MUJOCO_GL"] = "osmesa"
        os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
        return "osmesa"
    if ctypes.util.find_library("EGL"):
        os.environ["MUJOCO_GL"] = "egl"
        return "egl"
    return None


def loaded_backend() -> str | None:
    """The ``MUJOCO_GL`` value mujoco was imported with in this process ('' for its default,
    GLFW), or None when mujoco is not imported yet or does not say."""
    if "mujoco" not in sys.modules:
        return None
    gl = sys.modules.get("mujoco.rendering.classic.gl_context") or sys.modules.get("mujoco.gl_context")
    value = getattr(gl, "_MUJOCO_GL", None)
    return value if isinstance(value, str) else None


def gl_available() -> tuple[bool, str]:
    """(usable, backend or reason): can this process make a renderer? Tries a tiny one.

    The reason of a refusal starts with ``no OpenGL backend`` when there is none to use (none
    installed, GL disabled, or mujoco imported before a headless backend was chosen, with no
    display); any other reason is the error the tiny renderer raised.
    """
    env = os.environ.get("MUJOCO_GL", "").strip().lower()
    if env in DISABLED:
        return False, f"no OpenGL backend (MUJOCO_GL={env})"
    imported = "mujoco" in sys.modules
    if imported and "answer" in _probe:
        return _probe["answer"]
    if imported:
        chosen = loaded_backend()
        if chosen is not None and chosen.strip().lower() in DISABLED:
            return _remember(False, f"no OpenGL backend (mujoco was imported with MUJOCO_GL={chosen})")
        if chosen is not None and chosen not in HEADLESS and not os.environ.get("DISPLAY"):
            return _remember(False, f"no OpenGL backend: mujoco was imported with MUJOCO_GL={chosen or 'unset'} "
                                    "and there is no display (set MUJOCO_GL=osmesa or egl before it is imported)")
        backend = chosen or env or "glfw"
    else:
        backend = prepare_backend()
        if backend is None:
            return False, "no OpenGL backend (install libosmesa6 and set MUJOCO_GL=osmesa, or use EGL)"
    try:
        import mujoco

        m = mujoco.MjModel.from_xml_string("<mujoco><worldbody><geom size='.1'/></worldbody></mujoco>")
        r = mujoco.Renderer(m, 32, 32)
        r.close()
        return _remember(True, backend)
    except Exception as exc:  # any GL failure means: no rendering here
        return _remember(False, f"{backend}: {type(exc).__name__}: {exc}")


def _remember(ok: bool, why: str) -> tuple[bool, str]:
    _probe["answer"] = (ok, why)
    return ok, why


RENDER_AMBIENT = (0.25, 0.25, 0.25)  # [-] head light of the renders
RENDER_DIFFUSE = (0.35, 0.35, 0.35)
SKY_TOP = (0.62, 0.75, 0.88)  # [-] RGB of the sky at the top of a frame
SKY_HORIZON = (0.88, 0.89, 0.88)  # [-] and at its bottom


def _with_sky(img, depth):
    """``img`` (h, w, 3) uint8 with a vertical sky gradient where ``depth`` (h, w) [m] is at the
    far plane (nothing drawn)."""
    import numpy as np

    far = depth >= float(depth.max()) * 0.999
    if depth.max() <= 0 or not far.any():
        return img
    t = np.linspace(0.0, 1.0, img.shape[0])[:, None, None]
    sky = ((1 - t) * np.array(SKY_TOP) + t * np.array(SKY_HORIZON)) * 255.0
    out = img.copy()
    out[far] = np.broadcast_to(sky, img.shape)[far].astype(np.uint8)
    return out


def png_bytes(img) -> bytes:
    """An ``(h, w, 3)`` uint8 image as PNG bytes."""
    import matplotlib.image as mpimg

    buf = io.BytesIO()
    mpimg.imsave(buf, img, format="png")
    return buf.getvalue()


class FrameWriter:
    """Writes frames ``frame_0000.png``... of a :class:`sim.model.SimModel` into ``out_dir``;
    :meth:`image` gives one frame as an array (``size`` = (height, width) [px])."""

    def __init__(self, out_dir: Path | None, size: tuple[int, int] = (480, 640)) -> None:
        self.out_dir = Path(out_dir) if out_dir is not None else None
        if self.out_dir is not None:
            self.out_dir.mkdir(parents=True, exist_ok=True)
        self.size = (int(size[0]), int(size[1]))
        self._renderer = None
        self._model = None
        self.count = 0
        self.paths: list[Path] = []

    def image(self, sim):
        """The view of the platform and the wall now: a (height, width, 3) uint8 array."""
        import mujoco

        if self._renderer is None or self._model is not sim.model:
            self.close()
            g = sim.model.vis.global_  # the offscreen buffer must hold the frame
            g.offheight = max(int(g.offheight), self.size[0])
            g.offwidth = max(int(g.offwidth), self.size[1])
            self._renderer = mujoco.Renderer(sim.model, self.size[0], self.size[1])
            self._model = sim.model
            self._light(sim.model)
        self._renderer.update_scene(sim.data, self.camera(sim), scene_option=self._options())
        img = self._renderer.render()
        # the background: MuJoCo clears to black where nothing is drawn; those pixels (at the
        # far plane of the depth buffer) get a sky, light at the top, neutral at the horizon
        self._renderer.enable_depth_rendering()
        try:
            depth = self._renderer.render()
        finally:
            self._renderer.disable_depth_rendering()
        return _with_sky(img, depth)

    @staticmethod
    def _options():
        """Every geom group drawn (the floor is in group 3, kept out of the laser's ray casts)."""
        import mujoco

        opt = mujoco.MjvOption()
        opt.geomgroup[:] = 1
        return opt

    @staticmethod
    def _light(model) -> None:
        """A head light (ambient + diffuse) beside the model's sun, and no shadows (the sun
        straight down speckled the floor with shadow acne): the work's sides stay readable."""
        hl = model.vis.headlight
        hl.ambient[:] = RENDER_AMBIENT
        hl.diffuse[:] = RENDER_DIFFUSE
        model.light_castshadow[:] = 0  # the sun straight down speckles the floor with shadow acne

    @staticmethod
    def camera(sim):
        """A free camera on the work: looking at the middle of platform and tool point from the
        side, square to the line between them, so that the wall being built is in view."""
        import mujoco

        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        base = sim.data.qpos[sim.base_qpos]  # x, y [m], yaw [rad]
        site = getattr(sim, "site_tool", None)
        if site is None:
            cam.lookat[:] = (base[0], base[1], 0.8)
            cam.distance, cam.azimuth, cam.elevation = 6.0, 225.0, -25.0
            return cam
        tool = sim.data.site_xpos[site]  # the tool point, site frame [m]
        dx, dy = float(tool[0] - base[0]), float(tool[1] - base[1])
        reach = math.hypot(dx, dy)
        heading = math.degrees(math.atan2(dy, dx)) if reach > 0.05 else math.degrees(float(base[2]))
        # the station: platform, arm up to its linkage top (~3 m) and the brick being placed
        cam.lookat[:] = ((base[0] + tool[0]) / 2, (base[1] + tool[1]) / 2, 1.1)
        cam.distance, cam.azimuth, cam.elevation = 5.5 + 0.8 * reach, heading + 70.0, -20.0
        return cam

    def __call__(self, sim, label: str = "") -> Path:
        import matplotlib.image as mpimg

        if self.out_dir is None:
            raise ValueError("FrameWriter without out_dir: use image()")
        img = self.image(sim)
        p = self.out_dir / f"frame_{self.count:04d}.png"
        mpimg.imsave(p, img)
        self.count += 1
        self.paths.append(p)
        return p

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
