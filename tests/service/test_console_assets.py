"""What the console is served with (issue 16): compressed answers, content-hashed assets cached
for a year, the page itself revalidated; and ``GET /v1/robot``, the geometry the 3D replay
draws the robot with (the robot description's numbers, the same kinematics as motion.arm)."""
from __future__ import annotations

import re

import numpy as np
import pytest

from tests.service.conftest import auth, make_key

ROBOT_TOL_M = 1e-12  # [m] numbers handed through from the robot description


@pytest.fixture
def client(sqlite_url, settings_env):
    from fastapi.testclient import TestClient

    from service.app import create_app

    settings = settings_env(sqlite_url, WALLBUILDER_RATE_LIMIT="0")
    with TestClient(create_app(settings, start_engine=False)) as c:
        c.key = make_key(sqlite_url, "assets")
        yield c


def test_page_names_hashed_assets_cached_immutable(client) -> None:
    page = client.get("/")
    assert page.status_code == 200 and page.headers["cache-control"] == "no-cache"
    assets = re.findall(r'(?:src|href)="(/console/[0-9a-f]{12}/[^"]+)"', page.text)
    assert any(a.endswith("/app.js") for a in assets) and any(a.endswith("/style.css") for a in assets)
    for a in assets:
        r = client.get(a, headers={"Accept-Encoding": "gzip"})
        assert r.status_code == 200, a
        assert "immutable" in r.headers["cache-control"] and "max-age=31536000" in r.headers["cache-control"]
    prefix = assets[0].rsplit("/", 1)[0]
    viewer = client.get(prefix + "/vendor/viewer.js", headers={"Accept-Encoding": "gzip"})
    assert viewer.headers.get("content-encoding") == "gzip"
    assert viewer.num_bytes_downloaded < 0.5 * len(viewer.content)  # compressed on the wire
    unhashed = client.get("/console/app.js")
    assert unhashed.status_code == 200 and unhashed.headers["cache-control"] == "no-cache"


def test_json_answers_are_compressed_small_ones_not(client) -> None:
    h = {**auth(client.key), "Accept-Encoding": "gzip"}
    big = client.get("/openapi.json", headers=h)
    assert big.headers.get("content-encoding") == "gzip"
    small = client.get("/v1/health", headers=h)
    assert "content-encoding" not in small.headers


def test_robot_geometry_is_the_robot_description(client) -> None:
    from motion.robot import load_robot

    assert client.get("/v1/robot").status_code == 401
    g = client.get("/v1/robot", headers=auth(client.key)).json()
    r = load_robot()
    arm = g["arm"]
    for k in ("l", "L", "pivot_r", "pivot_z", "wrist_d"):
        assert arm[k] == pytest.approx(getattr(r.arm, k), abs=ROBOT_TOL_M)
    assert np.allclose(arm["tool_offset"], r.arm.tool_offset, atol=ROBOT_TOL_M)
    assert [j["name"] for j in arm["joints"]] == list(r.arm.names)
    assert np.allclose([[j["min"], j["max"]] for j in arm["joints"]], r.arm.joint_limits, atol=ROBOT_TOL_M)
    assert np.allclose(g["platform"]["arm_base"], r.platform.arm_base, atol=ROBOT_TOL_M)
    assert len(g["platform"]["wheels"]) == len(r.platform.wheels)


def test_layout_png_has_a_colour_per_wall() -> None:
    """Seen from above only the top course shows: colouring by course drew one colour."""
    import io

    from PIL import Image

    from service.jobs.artifacts import layout_png

    bricks = [{"id": f"{w}{i}", "wall": w, "course": c, "x": x0 + 0.22 * i, "y": y0, "yaw": 0.0, "length": 0.215,
               "width": 0.1025} for w, x0, y0 in (("A", 0.0, 0.0), ("B", 0.0, 1.0)) for i in range(6) for c in (1, 2)]
    img = np.asarray(Image.open(io.BytesIO(layout_png(bricks, "two walls"))).convert("RGB")).reshape(-1, 3).astype(int)
    saturated = img[(img.max(axis=1) - img.min(axis=1)) > 80]  # not black, white or grey
    hues = {tuple((c // 32).tolist()) for c in saturated}
    assert len(hues) >= 2, hues
