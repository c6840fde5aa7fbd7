"""Renders of a simulate job: a few PNG frames of the build, stored as job artifacts.

Options (checked by :func:`check_options`, errors name ``options.<field>``):

- ``render_every`` (int >= 0, default 0: none): a frame after every N-th brick; at most
  :data:`MAX_FRAMES` are kept: on a longer build the kept frames are thinned evenly (the
  interval doubles each time there would be more), and a last frame shows the end of the run;
- ``render_size`` ([height, width] px, default :data:`DEFAULT_SIZE`, at most
  :data:`MAX_SIZE`).

Rendering needs an OpenGL backend in the job's process: the worker processes choose a headless
one (:func:`prepare_process`, before mujoco is imported) and each job asks
:func:`sim.render.gl_available`. Without one the job writes no frames, says why in the
simulation's ``warnings`` and in ``result["renders"]``, and succeeds. A frame that fails to
render stops the frames, never the job.
"""
from __future__ import annotations

import logging
from typing import Any

log = logging.getLogger(__name__)

MAX_FRAMES = 12  # frames a job keeps, the end-of-run frame included
DEFAULT_SIZE = (240, 320)  # [px] (height, width)
MIN_SIDE = 16  # [px]
MAX_SIZE = (1080, 1920)  # [px] (height, width)
NAME_PREFIX = "render_"  # artifact names: render_01.png, render_02.png, ...


def is_render(name: str) -> bool:
    """Whether an artifact name is one of a job's renders (not a plot)."""
    return name.startswith(NAME_PREFIX) and name.endswith(".png")


def prepare_process() -> None:
    """In a job worker process before mujoco is imported: pick a headless GL backend
    (``MUJOCO_GL``: OSMesa, else EGL, unless already set) so that jobs can render."""
    try:
        from sim.render import prepare_backend
    except ImportError:  # no sim package: no simulate jobs either
        return
    backend = prepare_backend()
    log.debug("job process GL backend: %s", backend)


def check_options(options: dict) -> dict:
    """Validate and normalise ``render_every`` / ``render_size`` of a job's options; returns
    them as ``SimOptions`` fields (``render_size`` a tuple; the job default when absent)."""
    from service.errors import InvalidRequest

    out: dict[str, Any] = {}
    every = options.get("render_every", 0)
    if isinstance(every, bool) or not isinstance(every, int) or every < 0:
        raise InvalidRequest(f"options.render_every is a whole number >= 0 (0: no renders), not {every!r}",
                             code="invalid_option", path="options.render_every")
    out["render_every"] = every
    size = options.get("render_size", list(DEFAULT_SIZE))
    if (not isinstance(size, (list, tuple)) or len(size) != 2
            or any(isinstance(v, bool) or not isinstance(v, int) for v in size)):
        raise InvalidRequest(f"options.render_size is [height, width] in pixels, not {size!r}",
                             code="invalid_option", path="options.render_size")
    h, w = size
    if not (MIN_SIDE <= h <= MAX_SIZE[0] and MIN_SIDE <= w <= MAX_SIZE[1]):
        raise InvalidRequest(f"options.render_size [{h}, {w}]: height {MIN_SIDE}..{MAX_SIZE[0]} and width "
                             f"{MIN_SIDE}..{MAX_SIZE[1]} pixels", code="invalid_option", path="options.render_size")
    out["render_size"] = (h, w)
    return out


class JobFrames:
    """The ``frame_hook`` of :func:`sim.run.run_simulation` for a job: keeps at most
    ``max_frames - 1`` frames evenly spread over the build as PNG bytes, then :meth:`finish`
    adds the end of the run."""

    def __init__(self, every: int, size: tuple[int, int], max_frames: int = MAX_FRAMES) -> None:
        from sim.render import FrameWriter

        self.every = every
        self.size = size
        self.max_steps = max(max_frames - 1, 1)
        self.stride = 1  # of the hook's calls, one in ``stride`` is rendered
        self.calls = 0
        self.frames: list[dict[str, Any]] = []  # brick, bricks, sim_time_s, png
        self.error: str | None = None
        self._writer = FrameWriter(None, size)

    def __call__(self, sim, brick_id: str = "") -> str | None:
        """Called after every ``every``-th brick; returns the brick id of a kept frame."""
        from sim.render import png_bytes

        call = self.calls
        self.calls += 1
        if call % self.stride:
            return None
        try:
            png = png_bytes(self._writer.image(sim))
        except Exception as exc:
            self.error = f"{type(exc).__name__}: {exc}"
            self.close()
            raise  # sim.run stops calling the hook and warns
        self.frames.append({"brick": str(brick_id), "bricks": (call + 1) * self.every,
                            "sim_time_s": round(float(sim.data.time), 3), "png": png})
        if len(self.frames) > self.max_steps:  # thin: every other frame, twice the interval
            self.frames = self.frames[::2]
            self.stride *= 2
        return str(brick_id)

    def finish(self, sim) -> None:
        """Add a frame of the end of the run (unless the last frame already shows it)."""
        if sim is None or self.error is not None:
            return
        if self.frames and abs(self.frames[-1]["sim_time_s"] - round(float(sim.data.time), 3)) < 1e-9:
            return
        from sim.render import png_bytes

        try:
            png = png_bytes(self._writer.image(sim))
        except Exception as exc:  # the end frame is a nicety; the job goes on
            self.error = f"{type(exc).__name__}: {exc}"
            log.warning("end-of-run render failed", exc_info=True)
            return
        self.frames.append({"brick": None, "bricks": None, "sim_time_s": round(float(sim.data.time), 3),
                            "png": png, "end": True})

    def close(self) -> None:
        self._writer.close()

    def files(self) -> list[tuple[str, str, bytes]]:
        return [(f"{NAME_PREFIX}{i + 1:02d}.png", "image/png", f["png"]) for i, f in enumerate(self.frames)]

    def meta(self, backend: str) -> dict[str, Any]:
        frames = [{"name": f"{NAME_PREFIX}{i + 1:02d}.png", "brick": f["brick"], "bricks": f["bricks"],
                   "sim_time_s": f["sim_time_s"], "end": bool(f.get("end"))} for i, f in enumerate(self.frames)]
        out = {"status": "rendered" if frames else "none", "backend": backend, "every": self.every,
               "size": list(self.size), "interval_bricks": self.every * self.stride, "frames": frames,
               "reason": None}
        if self.error is not None:
            out["status"] = "failed" if not frames else "rendered"
            out["reason"] = f"rendering stopped: {self.error}"
        return out


def start(every: int, size: tuple[int, int]) -> tuple[JobFrames | None, dict[str, Any]]:
    """The hook for a job asking for renders, or None with ``result["renders"]`` saying why."""
    meta: dict[str, Any] = {"status": "off", "backend": None, "every": every, "size": list(size),
                            "frames": [], "reason": None}
    if not every:
        return None, meta
    from sim.render import gl_available

    ok, why = gl_available()
    if not ok:
        log.info("job renders skipped: %s", why)
        meta.update(status="no_backend", reason=why)  # no backend, or one that cannot make a context
        return None, meta
    return JobFrames(every, size), {**meta, "backend": why}
