"""Renders of simulate jobs (issue 7 section 3): the render options are checked at POST (422
naming the field); a job run by a pool process with an OpenGL backend stores PNG frames of the
requested size as artifacts; with GL disabled (``MUJOCO_GL=disable``, MuJoCo's own switch) the
job succeeds with a warning and no frames. Jobs run in real ``LocalEngine`` worker processes:
the backend is chosen there before mujoco is imported, as in the service.
"""
from __future__ import annotations

import ctypes.util
import io
import json
import math
import struct
import time
from pathlib import Path

import numpy as np
import pytest

from tests.plans import short_wall
from tests.service.conftest import auth, make_key, need_service

PLAN = json.dumps(short_wall("renders", 665)).encode()  # one short wall: 2 bricks of a 6-brick scene
SIZE = (120, 160)  # [px] (height, width): small, and not the job default
JOB_OPTIONS = {"max_bricks": 2, "home": False, "encoder_offsets": False, "seed": 1, "plots": False, "render_every": 1,
               "render_size": list(SIZE)}
JOB_TIMEOUT_S = 60.0


def png_size(data: bytes) -> tuple[int, int]:
    """(height, width) from a PNG's IHDR chunk; fails unless ``data`` is a PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    assert data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    return height, width


def need_gl() -> None:
    """OSMesa (installed by .ci/run) or EGL: fail on CI without them, skip elsewhere."""
    found = ctypes.util.find_library("OSMesa") or ctypes.util.find_library("EGL")
    need_service("an OpenGL backend (libosmesa6 or EGL)", bool(found), "neither libOSMesa nor libEGL is installed")


@pytest.fixture
def service(sqlite_url, settings_env):
    """An in-process API on SQLite and a factory of one-worker local pools (started lazily, so
    that a test can set the workers' environment first)."""
    from fastapi.testclient import TestClient

    from service.app import create_app
    from service.jobs.local import LocalEngine

    settings = settings_env(sqlite_url, WALLBUILDER_RATE_LIMIT="0")
    engines: list[LocalEngine] = []

    def pool() -> LocalEngine:
        engine = LocalEngine(sqlite_url, workers=1)
        engine.start()
        engines.append(engine)
        return engine

    with TestClient(create_app(settings, start_engine=False), raise_server_exceptions=False) as api:
        api.key_a = make_key(sqlite_url, "render")
        api.pool = pool
        try:
            yield api
        finally:
            for e in engines:
                e.shutdown()


def _plan(api) -> str:
    r = api.post("/v1/plans", content=PLAN,
                 headers={**auth(api.key_a), "Content-Type": "application/json"})
    assert r.status_code == 201, r.text
    return r.json()["id"]


def _outputs(api, job_id: str) -> tuple[dict, dict, dict]:
    """(result, report.json, artifacts by name) of a finished job, through the API."""
    h = auth(api.key_a)
    result = api.get(f"/v1/jobs/{job_id}/result", headers=h).json()
    report = api.get(f"/v1/jobs/{job_id}/artifacts/report.json", headers=h).json()
    arts = {a["name"]: a for a in api.get(f"/v1/jobs/{job_id}/artifacts", headers=h).json()}
    return result, report, arts


def _run(api, engine, plan_id: str, options: dict) -> dict:
    h = auth(api.key_a)
    r = api.post("/v1/jobs", json={"plan_id": plan_id, "kind": "simulate", "options": options}, headers=h)
    assert r.status_code == 202, r.text
    job = r.json()
    engine.submit(job["id"])
    deadline = time.monotonic() + JOB_TIMEOUT_S
    while (job := api.get(f"/v1/jobs/{job['id']}", headers=h).json())["state"] in ("queued", "running"):
        assert time.monotonic() < deadline, f"job still {job['state']} after {JOB_TIMEOUT_S} s"
        time.sleep(0.1)
    return job


@pytest.mark.parametrize("options, field", [
    ({"render_every": -1}, "render_every"),
    ({"render_every": 1.5}, "render_every"),
    ({"render_every": "2"}, "render_every"),
    ({"render_every": True}, "render_every"),
    ({"render_every": 1, "render_size": [240]}, "render_size"),
    ({"render_every": 1, "render_size": "240x320"}, "render_size"),
    ({"render_every": 1, "render_size": [240, 320.5]}, "render_size"),
    ({"render_every": 1, "render_size": [1081, 320]}, "render_size"),
    ({"render_every": 1, "render_size": [240, 1921]}, "render_size"),
    ({"render_every": 1, "render_size": [8, 320]}, "render_size"),
])
def test_bad_render_options_are_422_naming_the_field(service, options, field):
    r = service.post("/v1/jobs", json={"plan_id": _plan(service), "kind": "simulate", "options": options},
                     headers=auth(service.key_a))
    assert r.status_code == 422, r.text
    err = r.json()["error"]
    assert err["code"] == "invalid_option" and err["path"] == f"options.{field}"
    assert field in err["message"]


def test_largest_render_size_is_accepted(service):
    r = service.post("/v1/jobs", json={"plan_id": _plan(service), "kind": "simulate",
                                       "options": {"render_every": 0, "render_size": [1080, 1920]}},
                     headers=auth(service.key_a))
    assert r.status_code == 202, r.text


def test_simulate_job_stores_renders_of_the_requested_size(service):
    need_gl()
    job = _run(service, service.pool(), _plan(service), JOB_OPTIONS)
    assert job["state"] == "succeeded", job
    h = auth(service.key_a)
    result, report, arts = _outputs(service, job["id"])
    renders = report["renders"]
    assert result["renders"] == renders          # GET /v1/jobs/{id}/result carries the block too
    assert renders["status"] == "rendered" and renders["reason"] is None, renders
    assert renders["backend"] in ("osmesa", "egl") and renders["size"] == list(SIZE)
    # one frame after each of the two bricks (at its release); blended cycles leave the last
    # brick's place retract to run after it, so the end of the run is a frame of its own
    frames = renders["frames"]
    laid = [f for f in frames if not f.get("end")]
    assert [f["brick"] for f in laid] == [b["id"] for b in result["simulation"]["bricks"]]
    ends = [f for f in frames if f.get("end")]
    assert len(ends) <= 1 and frames[:len(laid)] == laid
    assert all(e["brick"] is None and e["sim_time_s"] > laid[-1]["sim_time_s"] for e in ends)
    names = sorted(n for n in arts if n.startswith("render_"))
    assert names == [f"render_{i + 1:02d}.png" for i in range(len(frames))] == [f["name"] for f in frames]
    import matplotlib.image as mpimg

    images = []
    for name in names:
        assert arts[name]["media_type"] == "image/png"
        data = service.get(f"/v1/jobs/{job['id']}/artifacts/{name}", headers=h).content
        assert png_size(data) == SIZE
        img = mpimg.imread(io.BytesIO(data), format="png")
        assert img.shape[:2] == SIZE
        assert img[..., :3].std() > 0.01  # a scene, not a blank frame
        images.append(img)
    assert not np.array_equal(images[0], images[1])  # the arm moved and a brick was laid
    assert not any("renders" in w for w in result["simulation"]["warnings"])


def test_without_a_renderer_the_job_succeeds_with_a_warning(service, monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "disable")  # inherited by the pool process started next
    job = _run(service, service.pool(), _plan(service), {**JOB_OPTIONS, "max_bricks": 1})
    assert job["state"] == "succeeded", job
    result, report, arts = _outputs(service, job["id"])
    assert report["renders"]["status"] == "no_backend" and report["renders"]["frames"] == []
    assert report["renders"]["reason"].startswith("no OpenGL backend")
    assert any(w.startswith("renders skipped: no OpenGL backend") for w in result["simulation"]["warnings"])
    assert result["simulation"]["bricks_placed"] == 1
    assert "placement_errors.csv" in arts and not any(n.startswith("render_") for n in arts)


class _StubWriter:
    """Stands in for sim.render.FrameWriter: a 4x6 image whose value is the call number."""

    def __init__(self) -> None:
        self.n = 0

    def image(self, sim):
        self.n += 1
        return np.full((4, 6, 3), self.n % 256, dtype=np.uint8)

    def close(self) -> None:
        pass


class _StubSim:
    def __init__(self) -> None:
        self.data = type("D", (), {"time": 0.0})()


@pytest.mark.parametrize("calls", [1, 5, 11, 12, 23, 100, 1000])
def test_frames_are_capped_and_spread_over_the_build(calls):
    """JobFrames keeps at most MAX_FRAMES - 1 frames during the run, evenly spaced from the
    first brick, and adds the end of the run unless the last frame shows it already."""
    from service.jobs.render import MAX_FRAMES, JobFrames

    every = 3
    frames = JobFrames(every, (4, 6))
    frames._writer = _StubWriter()
    sim = _StubSim()
    for k in range(calls):
        sim.data.time = float(k + 1)
        frames(sim, f"B{(k + 1) * every}")
    kept = [f["bricks"] for f in frames.frames]
    assert 1 <= len(kept) <= MAX_FRAMES - 1
    assert kept[0] == every
    steps = set(np.diff(kept)) if len(kept) > 1 else {frames.stride * every}
    assert steps == {frames.stride * every}
    assert len(kept) > (MAX_FRAMES - 1) // 2 or frames.stride == 1  # thinned no more than needed
    # skipped calls are not rendered: about MAX_FRAMES / 2 renders per doubling of the build
    assert frames._writer.n <= min(calls, MAX_FRAMES * (1 + math.log2(calls)))
    last_is_end = kept[-1] == calls * every
    frames.finish(sim)
    meta = frames.meta("stub")
    assert len(meta["frames"]) == len(kept) + (0 if last_is_end else 1) <= MAX_FRAMES
    assert meta["frames"][-1]["end"] == (not last_is_end)
    files = frames.files()
    assert [n for n, _, _ in files] == [f"render_{i + 1:02d}.png" for i in range(len(files))]
    assert all(png_size(data) == (4, 6) for _, _, data in files)
