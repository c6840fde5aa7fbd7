"""Hostile and broken CAD files: each gives a clear PlanError-derived error with a code, and
a bounded, seeded fuzz run over mutations of the example files never raises anything else.

The fuzz cases run in one child process (``python this_file.py SEED N``) under an address
space limit, with a per-case alarm, so that a parser crash or hang fails this test instead
of killing the test session; the child prints one JSON line per case.
"""
from __future__ import annotations

import json
import os
import random
import re
import resource
import signal
import subprocess
import sys
import traceback
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CAD = ROOT / "data" / "cad"
FUZZ_CASES = 120
FUZZ_SEED = 20261214
CASE_TIMEOUT_S = 20  # a single mutated file must parse (or fail) within this [s]


def _read(data: bytes, name: str, **options):
    from kbts.importers import read_plan_bytes

    return read_plan_bytes(data, name, **options)


def _err(data: bytes, name: str, **options):
    from kbts.errors import PlanError

    with pytest.raises(PlanError) as ei:
        _read(data, name, **options)
    e = ei.value
    assert e.code and e.code != "plan_error" and len(e.message) > 10
    return e


ROOM_IFC = (CAD / "angled.ifc").read_bytes()
ROOM_DXF = (CAD / "angled.dxf").read_bytes()


@pytest.mark.parametrize("data,name,code", [
    (b"", "x.ifc", "empty_file"),
    (b"", "x.dxf", "empty_file"),
    (b" \n\t\r\n", "x.dxf", "empty_file"),
    (ROOM_IFC[: len(ROOM_IFC) // 2], "x.ifc", "truncated_file"),
    (ROOM_IFC[:300], "x.ifc", "truncated_file"),
    (ROOM_DXF[: len(ROOM_DXF) // 2], "x.dxf", "truncated_file"),
    (ROOM_DXF[:40], "x.dxf", "truncated_file"),
    (bytes(random.Random(1).randbytes(20000)), "x.ifc", "invalid_ifc"),
    (bytes(random.Random(2).randbytes(20000)) + b"\n0\nEOF\n", "x.dxf", "invalid_dxf"),
    (b"\x00" * 4096, "x.dxf", "invalid_dxf"),
    (b"ISO-10303-21;\nHEADER;\x00\x01\x02ENDSEC;\nEND-ISO-10303-21;\n", "x.ifc", "invalid_ifc"),
    (ROOM_IFC, "x.dxf", "invalid_dxf"),  # the wrong reader for the content
    (ROOM_DXF, "x.ifc", "invalid_ifc"),
    (ROOM_IFC.replace(b"IFCWALL(", b"IFCSLAB("), "x.ifc", "no_walls"),
    (ROOM_DXF, "x.step", "unsupported_format"),
])
def test_broken_files_give_coded_errors(data, name, code):
    assert _err(data, name).code == code


def test_dxf_without_the_wall_layer():
    e = _err(ROOM_DXF, "x.dxf", wall_layer="A-WALL")
    assert e.code == "no_wall_layer" and "WALLS" in e.message and "OPENINGS" in e.message


def test_byte_order_mark_is_tolerated():
    res = _read(b"\xef\xbb\xbf" + ROOM_IFC, "x.ifc")
    assert len(res.plan["walls"]) == 2 and any("byte order mark" in w for w in res.warnings)


def test_truncated_files_can_be_read_when_asked():
    res = _read(ROOM_IFC[: int(len(ROOM_IFC) * 0.8)], "x.ifc", allow_truncated=True)
    assert any("truncated" in w for w in res.warnings)


def test_huge_files_are_refused_before_parsing():
    huge = b"0\nSECTION\n" + b"999\n" + b"x" * (65 * 2**20) + b"\n0\nEOF\n"
    assert _err(huge, "x.dxf").code == "file_too_large"
    assert _err(ROOM_IFC, "x.ifc", max_bytes=1000).code == "file_too_large"
    assert _err(ROOM_DXF, "x.dxf", max_entities=3).code == "too_many_entities"
    assert _err(ROOM_IFC, "x.ifc", max_entities=50).code == "too_many_entities"
    assert _err(ROOM_DXF, "x.dxf", max_walls=1).code == "too_many_walls"
    assert _err(ROOM_IFC, "x.ifc", max_walls=1).code == "too_many_walls"


def test_cyclic_placement_does_not_hang():
    text = ROOM_IFC.decode()
    m = re.search(r"#(\d+)=IFCLOCALPLACEMENT\((#\d+|\$),(#\d+)\)", text)
    cyc = text.replace(m.group(0), f"#{m.group(1)}=IFCLOCALPLACEMENT(#{m.group(1)},{m.group(3)})")
    try:
        res = _read(cyc.encode(), "x.ifc")
        assert any("placement" in w for w in res.warnings)
    except Exception as exc:  # all walls hang off that placement: a coded error is fine too
        from kbts.errors import PlanError

        assert isinstance(exc, PlanError) and exc.code == "no_walls"


def test_non_finite_numbers_in_dxf():
    text = ROOM_DXF.decode()
    bad = text.replace("\n 10\n0.0\n", "\n 10\nnan\n", 1).replace("\n 20\n0.0\n", "\n 20\ninf\n", 1)
    try:
        res = _read(bad.encode(), "x.dxf")
        from kbts.spec import parse_plan

        parse_plan(res.plan)
    except Exception as exc:
        from kbts.errors import PlanError

        assert isinstance(exc, PlanError), repr(exc)


# ---------------------------------------------------------------- fuzz

def _mutate(rng: random.Random, data: bytes) -> bytes:
    lines = data.split(b"\n")
    op = rng.randrange(8)
    if op == 0:  # flip bytes
        b = bytearray(data)
        for _ in range(rng.randint(1, 30)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b)
    if op == 1:  # truncate (and maybe keep the end marker so the parser must cope)
        cut = data[: rng.randrange(len(data))]
        return cut + (data[-40:] if rng.random() < 0.5 else b"")
    if op == 2:  # delete a run of lines
        i = rng.randrange(len(lines))
        del lines[i: i + rng.randint(1, 12)]
    elif op == 3:  # duplicate a run of lines
        i = rng.randrange(len(lines))
        lines[i:i] = lines[i: i + rng.randint(1, 12)]
    elif op == 4:  # replace numbers by hostile ones
        repl = [b"1e308", b"-1e308", b"nan", b"inf", b"-0", b"0", b"1e-320", b"123456789012345678901234567890"]
        for _ in range(rng.randint(1, 8)):
            i = rng.randrange(len(lines))
            lines[i] = re.sub(rb"-?\d+\.?\d*(E[-+]?\d+)?", rng.choice(repl), lines[i], count=1)
    elif op == 5:  # swap lines
        for _ in range(rng.randint(1, 6)):
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
    elif op == 6:  # splice in garbage
        i = rng.randrange(len(lines))
        lines.insert(i, bytes(rng.randbytes(rng.randint(1, 200))))
    else:  # dangling references / odd entity names
        for _ in range(rng.randint(1, 5)):
            i = rng.randrange(len(lines))
            lines[i] = re.sub(rb"#\d+", b"#999999", lines[i], count=1).replace(b"LINE", b"LYNE", 1)
    return b"\n".join(lines)


def _fuzz_main(seed: int, n: int) -> None:
    """Child process: run n mutated imports, print one JSON line per case."""
    resource.setrlimit(resource.RLIMIT_AS, (3 * 2**30, 3 * 2**30))
    import logging

    logging.disable(logging.CRITICAL)  # ezdxf logs every repair; keep the child's output clean
    from motion.errors import WallbuilderError
    from kbts.spec import parse_plan

    sources = [CAD / f for f in ("angled.ifc", "angled.dxf", "angled-faces.dxf", "room.ifc", "room.dxf",
                                 "room-faces.dxf", "house.ifc", "house-faces.dxf")]
    blobs = [(p.name, p.read_bytes()) for p in sources if p.exists()]
    rng = random.Random(seed)

    def alarm(signum, frame):
        raise TimeoutError("case took too long")

    signal.signal(signal.SIGALRM, alarm)
    for i in range(n):
        name, data = blobs[i % len(blobs)]
        mutated = _mutate(rng, data)
        print(json.dumps({"case": i, "file": name, "start": True}), flush=True)
        signal.alarm(CASE_TIMEOUT_S)
        try:
            res = _read(mutated, name)
            parse_plan(res.plan)
            out = {"case": i, "file": name, "ok": True}
        except WallbuilderError as exc:
            out = {"case": i, "file": name, "ok": True, "code": exc.code}
        except Exception as exc:  # noqa: BLE001 - what the test is looking for
            out = {"case": i, "file": name, "ok": False, "error": repr(exc)[:300],
                   "trace": traceback.format_exc()[-1500:]}
        finally:
            signal.alarm(0)
        print(json.dumps(out), flush=True)


def test_fuzzed_files_raise_only_package_errors():
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, __file__, str(FUZZ_SEED), str(FUZZ_CASES)], capture_output=True,
                          timeout=240, env=env, cwd=ROOT)
    rows = [json.loads(x) for x in proc.stdout.decode().splitlines() if x.startswith("{")]
    done = [r for r in rows if "ok" in r]
    last = rows[-1] if rows else None
    assert proc.returncode == 0, f"child died (rc {proc.returncode}) at {last}: {proc.stderr.decode()[-2000:]}"
    assert len(done) == FUZZ_CASES
    bad = [r for r in done if not r["ok"]]
    assert not bad, json.dumps(bad[:3], indent=1)
    codes = {r.get("code") for r in done}
    assert len(codes) >= 3  # the mutations reach several error paths, and some still import


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    _fuzz_main(int(sys.argv[1]), int(sys.argv[2]))
