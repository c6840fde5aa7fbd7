"""Robustness properties (seeded, bounded): whatever document comes in, parse_plan raises only
PlanError; whatever valid plan comes in, the layout raises only WallbuilderError subclasses.

A 500 in the API or a traceback in the CLI is always a bug; these properties look for them.
"""
from __future__ import annotations

import copy
import json
import math
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kbts.catalog import Catalog
from kbts.errors import PlanError
from kbts.importers import read_plan_bytes
from kbts.layout import layout_plan
from kbts.spec import check_plan, parse_plan
from motion.errors import WallbuilderError
from tests.slow_properties import examples

ROOT = Path(__file__).resolve().parents[2]
ROOM = json.loads((ROOT / "data" / "walls" / "room.json").read_text())
CATALOG = Catalog.from_seed()

FIELDS = ["schema", "name", "units", "defaults", "site", "walls", "pallets", "id", "start", "end", "base_z",
          "height", "thickness", "bond", "brick", "mortar", "bed_joint", "head_joint", "head_joint_tolerance",
          "openings", "kind", "offset", "width", "sill", "head", "boundary", "reflectors", "obstacles",
          "polygon", "position", "yaw", "type"]

scalars = st.one_of(
    st.none(), st.booleans(),
    st.integers(min_value=-10**30, max_value=10**30), st.sampled_from([0, -1, 10**400, -(10**400)]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["mm", "m", "auto", "door", "window", "stretcher", "english", "flemish", "header", "stack",
                     "uk-215x102.5x65", "m4", "euro-1200x800", "wallbuilder/plan@1", "", "[bold]x"]),
    st.text(max_size=12),
)
json_values = st.recursive(
    scalars,
    lambda children: st.one_of(st.lists(children, max_size=5),
                               st.dictionaries(st.one_of(st.sampled_from(FIELDS), st.text(max_size=6)), children,
                                               max_size=6)),
    max_leaves=25,
)


def _paths(node, path=()):
    yield path
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, path + (i,))


ROOM_PATHS = [p for p in _paths(ROOM) if p]


@st.composite
def mutated_room(draw):
    """room.json with one to three places replaced by arbitrary JSON values (or removed)."""
    doc = copy.deepcopy(ROOM)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(ROOM_PATHS))
        cur = doc
        try:
            for p in path[:-1]:
                cur = cur[p]
            if draw(st.booleans()) and isinstance(cur, dict):
                cur.pop(path[-1], None)
            else:
                cur[path[-1]] = draw(json_values)
        except (KeyError, IndexError, TypeError):
            continue  # an earlier mutation removed or replaced the parent
    return doc


def _parse_only_plan_errors(doc) -> None:
    try:
        plan = parse_plan(doc)
    except PlanError:
        return
    try:
        check_plan(plan, CATALOG)
    except PlanError:
        pass


@settings(max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(json_values)
def test_parse_plan_of_any_json_raises_only_plan_errors(doc) -> None:
    _parse_only_plan_errors(doc)


@settings(max_examples=250, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(mutated_room())
def test_parse_plan_of_a_mutated_plan_raises_only_plan_errors(doc) -> None:
    _parse_only_plan_errors(doc)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(st.binary(max_size=200) | st.text(max_size=200).map(str.encode))
def test_reading_any_bytes_raises_only_plan_errors(data: bytes) -> None:
    try:
        parse_plan(read_plan_bytes(data, "fuzz.json").plan)
    except PlanError:
        pass


# -- layout of random valid plans ------------------------------------------------------------

BRICKS = {"uk-215x102.5x65": 102.5, "de-nf-240x115x71": 115, "us-modular-194x92x57": 92}


@st.composite
def valid_plans(draw):
    """A few walls (free, corners, T, crossing, collinear) with openings, joints and bonds the
    catalogue allows; some are still refused by check_plan or the layout (and must say why)."""
    brick = draw(st.sampled_from(sorted(BRICKS)))
    width = BRICKS[brick]
    bond = draw(st.sampled_from(["stretcher", "stretcher", "stack", "english", "flemish", "header"]))
    b = CATALOG.bricks[brick]
    thickness = b.length * 1e3 if bond in ("english", "flemish", "header") else width
    walls = []
    shape = draw(st.sampled_from(["free", "corner", "tee", "cross", "collinear", "rect"]))
    L = draw(st.floats(600, 6000))
    H = draw(st.floats(200, 2400))
    M = draw(st.floats(600, 6000))
    if shape == "free":
        segs = [((0, 0), (L, 0))]
    elif shape == "corner":
        segs = [((0, 0), (L, 0)), ((L, 0), (L, M))]
    elif shape == "tee":
        s = draw(st.floats(0.2, 0.8)) * L
        segs = [((0, 0), (L, 0)), ((s, 0), (s, M))]
    elif shape == "cross":
        s = draw(st.floats(0.2, 0.8)) * L
        segs = [((0, 0), (L, 0)), ((s, -M / 2), (s, M / 2))]
    elif shape == "collinear":
        segs = [((0, 0), (L, 0)), ((L, 0), (L + M, 0))]
    else:
        segs = [((0, 0), (L, 0)), ((L, 0), (L, M)), ((L, M), (0, M)), ((0, M), (0, 0))]
    yaw = draw(st.floats(-math.pi, math.pi))
    c, s_ = math.cos(yaw), math.sin(yaw)
    for i, (p, q) in enumerate(segs):
        rot = lambda pt: [pt[0] * c - pt[1] * s_ + 1000.0, pt[0] * s_ + pt[1] * c - 500.0]  # noqa: E731
        w = {"id": f"W{i}", "start": rot(p), "end": rot(q), "height": H}
        length = math.dist(p, q)
        if draw(st.booleans()) and length > 1500:
            width_o = draw(st.floats(300, min(1800.0, length - 900)))
            off = draw(st.floats(450, length - width_o - 450))
            door = draw(st.booleans())
            sill = 0.0 if door else draw(st.floats(0, H / 3))
            head = draw(st.floats(sill + 150, H)) if H > sill + 150 else H
            w["openings"] = [{"id": "O", "kind": "door" if door else "window", "offset": off, "width": width_o,
                              "sill": sill, "head": head}]
        walls.append(w)
    return {"units": "mm", "defaults": {"brick": brick, "mortar": "m4", "bond": bond, "thickness": thickness,
                                        "bed_joint": 10, "head_joint": draw(st.sampled_from([8, 10, 12])),
                                        "head_joint_tolerance": draw(st.sampled_from([0, 1, 2, 3]))},
            "walls": walls}


@settings(max_examples=examples(suite=30, full=80), deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(valid_plans())
def test_layout_of_valid_plans_raises_only_wallbuilder_errors(doc) -> None:
    try:
        plan = parse_plan(doc)
        check_plan(plan, CATALOG)
    except PlanError:
        return
    try:
        layout = layout_plan(plan, CATALOG)
    except WallbuilderError as exc:
        assert exc.code and exc.message and "\n" not in exc.message
        return
    assert len(layout.bricks) > 0 or all(w.openings for w in plan.walls)
    json.dumps(layout.to_json(), allow_nan=False)  # the document is valid JSON: no NaN or inf
