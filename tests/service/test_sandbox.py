"""CAD uploads are parsed in a child process with time and memory limits."""
from __future__ import annotations

import pytest

from service.errors import SandboxError
from service.sandbox import parse_in_sandbox
from tests.service.conftest import DATA, auth

HELPERS = "tests.service.sandbox_targets"


def test_dxf_and_ifc_upload_through_the_sandbox(api):
    for name in ("angled.dxf", "angled.ifc"):
        data = (DATA / "cad" / name).read_bytes()
        r = api.post("/v1/plans", files={"file": (name, data, "application/octet-stream")}, headers=auth(api.key_a))
        assert r.status_code == 201, (name, r.text)
        assert r.json()["source_format"] == name.rsplit(".", 1)[1]
        assert r.json()["summary"]["walls"] >= 2


def test_broken_dxf_is_a_clean_422(api):
    r = api.post("/v1/plans", files={"file": ("bad.dxf", b"0\nSECTION\n2\nENTITIES\n0\nLINE\n8\n", "application/dxf")},
                 headers=auth(api.key_a))
    assert r.status_code == 422, r.text
    assert set(r.json()["error"]) == {"code", "message", "path"}


def test_time_limit():
    with pytest.raises(SandboxError) as exc:
        parse_in_sandbox(b"", "x.dxf", timeout_s=1.5, target=f"{HELPERS}:spin")
    assert exc.value.code == "parse_timeout"


def test_memory_limit():
    with pytest.raises(SandboxError) as exc:
        parse_in_sandbox(b"", "x.dxf", timeout_s=20, memory_bytes=400 * 2**20, target=f"{HELPERS}:hog")
    assert exc.value.code == "parse_memory"


def test_crash_is_contained():
    with pytest.raises(SandboxError) as exc:
        parse_in_sandbox(b"", "x.dxf", timeout_s=20, target=f"{HELPERS}:segfault")
    assert exc.value.code == "parse_crashed"
