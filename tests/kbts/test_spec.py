"""The plan format: unit conversion, defaults, and every bad input of issue 2 §6 with its path."""
from __future__ import annotations

import copy
import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from kbts.catalog import Catalog
from kbts.errors import ImportError_, PlanError
from kbts.importers import ImportResult, read_plan_bytes, read_plan_file
from kbts.spec import WallPlan, check_plan, json_path, parse_plan, plan_json_schema

TOL_LENGTH = 1e-12  # [m] exact scaling up to float rounding

ISSUE_EXAMPLE = {
    "schema": "wallbuilder/plan@1",
    "name": "garden wall",
    "units": "mm",
    "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "stretcher",
                 "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
    "site": {"boundary": [[-5000, -5000], [8000, -5000], [8000, 5000], [-5000, 5000]],
             "reflectors": [[-4000, -4000, 500], [7000, -4000, 500], [0, 4500, 500]]},
    "walls": [
        {"id": "W1", "start": [0, 0], "end": [2240, 0], "base_z": 0, "height": 750,
         "thickness": 102.5, "bond": "stretcher", "brick": "uk-215x102.5x65",
         "openings": [{"id": "O1", "kind": "window", "offset": 500, "width": 900, "sill": 300, "head": 600}]}
    ],
    "pallets": "auto",
}


def doc() -> dict:
    return copy.deepcopy(ISSUE_EXAMPLE)


@pytest.fixture(scope="module")
def catalog() -> Catalog:
    return Catalog.from_seed()


def _second_wall(d: dict) -> dict:
    w = copy.deepcopy(d["walls"][0])
    w.update(id="W2", start=[0, 1000], end=[3000, 1000], openings=[])
    d["walls"].append(w)
    return w


# -- the good path --------------------------------------------------------------------------

def test_issue_example_parses_in_metres(catalog: Catalog) -> None:
    plan = parse_plan(doc())
    check_plan(plan, catalog)
    w = plan.walls[0]
    assert plan.units == "mm" and plan.schema_ == "wallbuilder/plan@1"
    assert w.end == pytest.approx((2.24, 0.0), abs=TOL_LENGTH)
    assert w.height == pytest.approx(0.75, abs=TOL_LENGTH)
    assert w.thickness == pytest.approx(0.1025, abs=TOL_LENGTH)
    assert w.bed_joint == pytest.approx(0.010) and w.head_joint_tolerance == pytest.approx(0.002)
    assert w.length == pytest.approx(2.24) and w.direction == pytest.approx((1.0, 0.0)) and w.yaw == 0.0
    o = w.openings[0]
    assert (o.offset, o.width, o.sill, o.head) == pytest.approx((0.5, 0.9, 0.3, 0.6))
    assert plan.site.reflectors[2] == pytest.approx((0.0, 4.5, 0.5))
    assert plan.site.boundary[1] == pytest.approx((8.0, -5.0))
    assert plan.pallets == "auto"


def test_mm_and_m_documents_give_the_same_plan() -> None:
    mm = parse_plan(doc())
    d = doc()
    d["units"] = "m"
    d["defaults"].update(bed_joint=0.010, head_joint=0.010, head_joint_tolerance=0.002)
    d["site"]["boundary"] = [[x / 1000 for x in p] for p in d["site"]["boundary"]]
    d["site"]["reflectors"] = [[x / 1000 for x in p] for p in d["site"]["reflectors"]]
    w = d["walls"][0]
    w.update(end=[2.24, 0], height=0.75, thickness=0.1025)
    w["openings"][0].update(offset=0.5, width=0.9, sill=0.3, head=0.6)
    m = parse_plan(d)
    a, b = mm.model_dump(), m.model_dump()
    a.pop("units"), b.pop("units")
    _assert_close(a, b)


def _assert_close(a, b) -> None:
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            _assert_close(a[k], b[k])
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            _assert_close(x, y)
    elif isinstance(a, float):
        assert a == pytest.approx(b, abs=1e-12)
    else:
        assert a == b


def test_yaw_is_not_scaled_by_units() -> None:
    d = doc()
    d["site"]["start"] = [1000, 2000, 1.5]
    d["site"]["obstacles"] = [{"id": "skip", "polygon": [[0, 0], [2000, 0], [2000, 1000]], "height": 1500}]
    d["pallets"] = [{"id": "P1", "position": [3000, -1000], "yaw": 0.5, "type": "euro-1200x800",
                     "brick": "uk-215x102.5x65"}]
    plan = parse_plan(d)
    assert plan.site.start == pytest.approx((1.0, 2.0, 1.5))
    assert plan.site.obstacles[0].polygon[1] == pytest.approx((2.0, 0.0))
    assert plan.site.obstacles[0].height == pytest.approx(1.5)
    assert plan.pallets[0].position == pytest.approx((3.0, -1.0)) and plan.pallets[0].yaw == 0.5
    check_plan(plan, Catalog.from_seed())  # a valid pallet list passes the catalogue checks


def test_defaults_resolve_into_every_wall_and_walls_override() -> None:
    d = doc()
    w2 = _second_wall(d)
    for f in ("bond", "brick"):
        w2.pop(f)
    w2.update(mortar="m6", head_joint=12)
    d["defaults"]["thickness"] = 102.5
    d["walls"][0].pop("thickness")
    plan = parse_plan(d)
    assert plan.walls[0].thickness == pytest.approx(0.1025)
    assert plan.walls[1].brick == "uk-215x102.5x65" and plan.walls[1].bond == "stretcher"
    assert plan.walls[1].mortar == "m6" and plan.walls[0].mortar == "m4"
    assert plan.walls[1].head_joint == pytest.approx(0.012) and plan.walls[0].head_joint == pytest.approx(0.010)


def test_plan_is_frozen() -> None:
    plan = parse_plan(doc())
    with pytest.raises(ValidationError):
        plan.walls[0].height = 2.0  # type: ignore[misc]


def test_input_document_is_not_modified() -> None:
    d = doc()
    before = copy.deepcopy(d)
    parse_plan(d)
    assert d == before


def test_json_schema_describes_the_document() -> None:
    s = plan_json_schema()
    json.dumps(s)
    assert s["$id"] == "wallbuilder/plan@1"
    assert set(s["required"]) == {"units", "walls"}
    assert "schema" in s["properties"] and "pallets" in s["properties"]
    wall = s["$defs"]["Wall"]
    assert "brick" not in wall["required"] and "height" in wall["required"]


def test_json_path_format() -> None:
    assert json_path(("walls", 2, "openings", 0, "width")) == "walls[2].openings[0].width"
    assert json_path(("units",)) == "units"


# -- bad input: every case of issue 2 §6 names its path ----------------------------------------

def _set(path: list, value):
    def f(d: dict) -> None:
        cur = d
        for p in path[:-1]:
            cur = cur[p]
        cur[path[-1]] = value
    return f


def _pop(path: list):
    def f(d: dict) -> None:
        cur = d
        for p in path[:-1]:
            cur = cur[p]
        del cur[path[-1]]
    return f


def _add_opening(**o):
    def f(d: dict) -> None:
        d["walls"][0]["openings"].append({"id": "O2", "kind": "window", "sill": 300, "head": 600, **o})
    return f


def _dup_wall(d: dict) -> None:
    w = _second_wall(d)
    w["id"] = "W1"


def _dup_pallet(d: dict) -> None:
    p = {"id": "P1", "position": [0, -2000], "type": "euro-1200x800", "brick": "uk-215x102.5x65"}
    d["pallets"] = [p, dict(p, position=[2000, -2000])]


def _wall2(**kw):
    def f(d: dict) -> None:
        _second_wall(d).update(kw)
    return f


STRUCTURAL = [
    # (case, mutate, path, code)
    ("missing units", _pop(["units"]), "units", "missing_field"),
    ("unknown units", _set(["units"], "cm"), "units", "unknown_units"),
    ("missing walls", _pop(["walls"]), "walls", "missing_field"),
    ("empty walls", _set(["walls"], []), "walls", "invalid_value"),
    ("missing height", _pop(["walls", 0, "height"]), "walls[0].height", "missing_field"),
    ("missing wall id", _pop(["walls", 0, "id"]), "walls[0].id", "missing_field"),
    ("missing opening width", _pop(["walls", 0, "openings", 0, "width"]), "walls[0].openings[0].width", "missing_field"),
    ("missing brick nowhere", lambda d: (d["defaults"].pop("brick"), d["walls"][0].pop("brick")), "walls[0].brick", "missing_field"),
    ("unknown field", _set(["walls", 0, "heigth"], 3), "walls[0].heigth", "unknown_field"),
    ("negative height", _set(["walls", 0, "height"], -750), "walls[0].height", "invalid_dimension"),
    ("zero thickness", _set(["walls", 0, "thickness"], 0), "walls[0].thickness", "invalid_dimension"),
    ("negative bed joint", _set(["defaults", "bed_joint"], -1), "defaults.bed_joint", "invalid_dimension"),
    ("negative width", _set(["walls", 0, "openings", 0, "width"], -900), "walls[0].openings[0].width", "invalid_dimension"),
    ("negative offset", _set(["walls", 0, "openings", 0, "offset"], -5), "walls[0].openings[0].offset", "invalid_dimension"),
    ("nan height", _set(["walls", 0, "height"], float("nan")), "walls[0].height", "not_finite"),
    ("inf end", _set(["walls", 0, "end"], [float("inf"), 0]), "walls[0].end[0]", "not_finite"),
    ("string height", _set(["walls", 0, "height"], "tall"), "walls[0].height", "invalid_type"),
    # a numeric string must not slip past unit conversion and become 750 m
    ("numeric string height", _set(["walls", 0, "height"], "750"), "walls[0].height", "invalid_type"),
    ("boolean width", _set(["walls", 0, "openings", 0, "width"], True), "walls[0].openings[0].width", "invalid_type"),
    ("short point", _set(["walls", 0, "start"], [0]), "walls[0].start", "invalid_value"),
    ("bad bond name", _set(["walls", 0, "bond"], "running"), "walls[0].bond", "invalid_value"),
    ("bad opening kind", _set(["walls", 0, "openings", 0, "kind"], "hatch"), "walls[0].openings[0].kind", "invalid_value"),
    ("zero-length wall", _set(["walls", 0, "end"], [0, 0]), "walls[0].end", "zero_length_wall"),
    ("opening starts past end", _set(["walls", 0, "openings", 0, "offset"], 2240), "walls[0].openings[0].offset", "opening_outside_wall"),
    ("opening runs past end", _set(["walls", 0, "openings", 0, "width"], 1800), "walls[0].openings[0].width", "opening_outside_wall"),
    ("opening above height", _set(["walls", 0, "openings", 0, "head"], 800), "walls[0].openings[0].head", "opening_outside_wall"),
    ("head below sill", _set(["walls", 0, "openings", 0, "head"], 200), "walls[0].openings[0].head", "invalid_dimension"),
    ("door with sill", lambda d: d["walls"][0]["openings"][0].update(kind="door", sill=100), "walls[0].openings[0].sill", "invalid_value"),
    ("overlapping openings", _add_opening(offset=1200, width=300), "walls[0].openings[1].offset", "opening_overlap"),
    ("duplicate opening id", _add_opening(id="O1", offset=1600, width=300), "walls[0].openings[1].id", "duplicate_id"),
    ("duplicate wall id", _dup_wall, "walls[1].id", "duplicate_id"),
    ("duplicate pallet id", _dup_pallet, "pallets[1].id", "duplicate_id"),
    ("pallets not auto", _set(["pallets"], "manual"), "pallets", "invalid_value"),
    ("pallet without brick", _set(["pallets"], [{"id": "P1", "position": [0, 0], "type": "euro-1200x800"}]), "pallets[0].brick", "missing_field"),
    ("reflector with two coords", _set(["site", "reflectors", 1], [1, 2]), "site.reflectors[1]", "invalid_value"),
    ("boundary of two points", _set(["site", "boundary"], [[0, 0], [1, 1]]), "site.boundary", "invalid_value"),
    ("duplicate obstacle id", _set(["site", "obstacles"], [
        {"id": "A", "polygon": [[0, 0], [1, 0], [1, 1]], "height": 1},
        {"id": "A", "polygon": [[5, 0], [6, 0], [6, 1]], "height": 1}]), "site.obstacles[1].id", "duplicate_id"),
    ("second wall's bad field", _wall2(height=-1), "walls[1].height", "invalid_dimension"),
    # numbers no float can hold, or no site needs (the layout would run for hours or overflow)
    ("integer too large for a float", _set(["walls", 0, "height"], 10**400), "walls[0].height", "not_finite"),
    ("huge coordinate", _set(["walls", 0, "end"], [1e300, 0]), "walls[0].end[0]", "invalid_dimension"),
    ("coordinate beyond 1000 km", _set(["walls", 0, "end"], [1e12, 0]), "walls[0].end[0]", "invalid_dimension"),
    ("huge base", _set(["walls", 0, "base_z"], 1e300), "walls[0].base_z", "invalid_dimension"),
    ("huge pallet yaw", _set(["pallets"], [{"id": "P1", "position": [0, -2000], "yaw": 1e300,
                                             "type": "euro-1200x800", "brick": "uk-215x102.5x65"}]),
     "pallets[0].yaw", "invalid_dimension"),
    ("huge reflector", _set(["site", "reflectors", 0], [0, 0, -1e10]), "site.reflectors[0][2]", "invalid_dimension"),
    ("wall shorter than 1 um", _set(["walls", 0, "end"], [1e-9, 0]), "walls[0].end", "zero_length_wall"),
    ("very long name", _set(["name"], "x" * 10_000), "name", "invalid_value"),
    ("very long wall id", _set(["walls", 0, "id"], "W" * 1000), "walls[0].id", "invalid_value"),
    ("very long default brick", _set(["defaults", "brick"], "b" * 1000), "defaults.brick", "invalid_value"),
    ("walls not a list", _set(["walls"], {"W1": {}}), "walls", "invalid_type"),
    ("wall not an object", _set(["walls"], [5]), "walls[0]", "invalid_type"),
    ("openings not a list", _set(["walls", 0, "openings"], {"id": 1}), "walls[0].openings", "invalid_type"),
    ("defaults not an object", _set(["defaults"], 5), "defaults", "invalid_type"),
    ("units not a string", _set(["units"], ["mm"]), "units", "unknown_units"),
    ("wrong schema", _set(["schema"], "wallbuilder/plan@2"), "schema", "invalid_value"),
    ("point with three values", _set(["walls", 0, "start"], [0, 0, 0]), "walls[0].start", "invalid_value"),
]


@pytest.mark.parametrize("mutate,path,code", [c[1:] for c in STRUCTURAL], ids=[c[0] for c in STRUCTURAL])
def test_bad_plan_names_its_path(mutate, path: str, code: str) -> None:
    d = doc()
    mutate(d)
    with pytest.raises(PlanError) as info:
        parse_plan(d)
    err = info.value
    assert (err.path, err.code) == (path, code), str(err)
    text = str(err)
    assert text.startswith(f"{path}: ")
    assert "pydantic" not in text and "validation error" not in text.lower() and "\n" not in text
    assert len(text) < 400  # the user's value is quoted, not dumped


def test_short_point_message_names_the_shape() -> None:
    d = doc()
    d["site"]["reflectors"][0] = [0, 0]
    with pytest.raises(PlanError, match=r"must be \[x, y, z\]"):
        parse_plan(d)


def test_message_quotes_the_users_value_in_plan_units() -> None:
    d = doc()
    d["walls"][0]["openings"][0]["width"] = 1800
    with pytest.raises(PlanError) as info:
        parse_plan(d)
    assert "2300 mm" in info.value.message and "2240 mm" in info.value.message
    d = doc()
    d["walls"][0]["height"] = -750
    with pytest.raises(PlanError) as info:
        parse_plan(d)
    assert "-750" in info.value.message


def test_unknown_field_says_did_you_mean() -> None:
    d = doc()
    d["walls"][0]["openings"][0]["sil"] = 300
    with pytest.raises(PlanError, match=r"did you mean 'sill'") as info:
        parse_plan(d)
    assert info.value.path == "walls[0].openings[0].sil"
    d = doc()
    d["site"]["obstacle"] = []
    with pytest.raises(PlanError, match=r"did you mean 'obstacles'"):
        parse_plan(d)


def test_stacked_openings_that_do_not_overlap_are_allowed() -> None:
    d = doc()
    d["walls"][0]["height"] = 1500
    d["walls"][0]["openings"].append({"id": "O2", "kind": "window", "offset": 500, "width": 900, "sill": 900, "head": 1200})
    assert len(parse_plan(d).walls[0].openings) == 2


def test_not_a_dict_is_a_plan_error() -> None:
    with pytest.raises(PlanError):
        parse_plan([1, 2])  # type: ignore[arg-type]


# -- catalogue checks ---------------------------------------------------------------------------

CATALOGUE_CASES = [
    ("unknown brick", _set(["walls", 0, "brick"], "uk-215x102x65"), "walls[0].brick", "unknown_brick", "uk-215x102.5x65"),
    ("unknown default brick", lambda d: (d["defaults"].update(brick="uk-brick"), d["walls"][0].pop("brick")),
     "defaults.brick", "unknown_brick", "uk-215x102.5x65"),
    ("unknown mortar", _set(["defaults", "mortar"], "m5"), "defaults.mortar", "unknown_mortar", "'m"),
    ("unknown wall mortar", _set(["walls", 0, "mortar"], "M4"), "walls[0].mortar", "unknown_mortar", "'m4'"),
    ("english bond on a half-brick wall", _set(["walls", 0, "bond"], "english"), "walls[0].bond", "bond_thickness", "215 mm"),
    ("flemish bond on a half-brick wall", _set(["walls", 0, "bond"], "flemish"), "walls[0].bond", "bond_thickness", "215 mm"),
    ("header bond on a half-brick wall", _set(["walls", 0, "bond"], "header"), "walls[0].bond", "bond_thickness", "215 mm"),
    ("stretcher bond on a one-brick wall", _set(["walls", 0, "thickness"], 215), "walls[0].bond", "bond_thickness", "102.5 mm"),
    ("stack bond on a one-brick wall", lambda d: d["walls"][0].update(bond="stack", thickness=215), "walls[0].bond",
     "bond_thickness", "102.5 mm"),
    ("wall shorter than the minimum cut", lambda d: d["walls"][0].update(end=[40, 0], openings=[]), "walls[0].end",
     "wall_too_short", "53.75 mm"),
    ("wall lower than one course", lambda d: d["walls"][0].update(height=50, openings=[]), "walls[0].height",
     "wall_too_low", "75 mm"),
    ("bed joint outside mortar range", _set(["walls", 0, "bed_joint"], 2), "walls[0].bed_joint", "joint_out_of_range", "6 mm"),
    ("thin-bed mortar with 10 mm joints", _set(["walls", 0, "mortar"], "thin-bed"), "walls[0].bed_joint",
     "joint_out_of_range", "3 mm"),
    ("unknown pallet type", _set(["pallets"], [{"id": "P1", "position": [0, -2000], "type": "euro-1200x80",
                                                 "brick": "uk-215x102.5x65"}]), "pallets[0].type", "unknown_pallet_type",
     "euro-1200x800"),
    ("unknown pallet brick", _set(["pallets"], [{"id": "P1", "position": [0, -2000], "type": "euro-1200x800",
                                                  "brick": "de-nf-240x115x72"}]), "pallets[0].brick", "unknown_brick",
     "de-nf-240x115x71"),
    ("pallet of a brick no wall uses", _set(["pallets"], [{"id": "P1", "position": [0, -2000], "type": "euro-1200x800",
                                                            "brick": "de-nf-240x115x71"}]), "pallets[0].brick",
     "pallet_brick_unused", "uk-215x102.5x65"),
    ("pallet type for another brick", lambda d: (
        d.update(pallets=[{"id": "P1", "position": [0, -2000], "type": "euro-1200x800-nf", "brick": "uk-215x102.5x65"}])),
     "pallets[0].brick", "pallet_brick_mismatch", "de-nf-240x115x71"),
]


@pytest.mark.parametrize("mutate,path,code,hint", [c[1:] for c in CATALOGUE_CASES], ids=[c[0] for c in CATALOGUE_CASES])
def test_catalogue_check_names_its_path(catalog: Catalog, mutate, path: str, code: str, hint: str) -> None:
    d = doc()
    mutate(d)
    plan = parse_plan(d)
    with pytest.raises(PlanError) as info:
        check_plan(plan, catalog)
    assert (info.value.path, info.value.code) == (path, code), str(info.value)
    assert hint in info.value.message


def test_did_you_mean_suggests_the_close_id(catalog: Catalog) -> None:
    d = doc()
    d["walls"][0]["brick"] = "de-nf-240x115x17"
    with pytest.raises(PlanError, match=r"did you mean 'de-nf-240x115x71'"):
        check_plan(parse_plan(d), catalog)


def test_english_bond_on_a_one_brick_wall_is_accepted(catalog: Catalog) -> None:
    d = doc()
    d["walls"][0].update(bond="english", thickness=215)
    check_plan(parse_plan(d), catalog)
    d["walls"][0].update(bond="flemish", brick="de-nf-240x115x71", thickness=240, mortar="m6", bed_joint=12)
    check_plan(parse_plan(d), catalog)


# -- importers ------------------------------------------------------------------------------------

def test_read_plan_bytes_json_round_trip() -> None:
    res = read_plan_bytes(json.dumps(ISSUE_EXAMPLE).encode(), "garden.json")
    assert isinstance(res, ImportResult) and res.source_format == "json" and res.warnings == []
    assert res.plan == ISSUE_EXAMPLE
    parse_plan(res.plan)


def test_read_plan_file(tmp_path) -> None:
    p = tmp_path / "plan.JSON"
    p.write_bytes(b"\xef\xbb\xbf" + json.dumps(ISSUE_EXAMPLE).encode())  # BOM, upper-case suffix
    assert read_plan_file(p).plan["name"] == "garden wall"


@pytest.mark.parametrize("data,filename,code", [
    (b'{"units": "mm", ', "p.json", "invalid_json"),
    (b"\xff\xfe\x00", "p.json", "invalid_json"),
    (b"[1, 2]", "p.json", "invalid_type"),
    (b"", "p.json", "empty_file"),
    (b" \n\t", "p.json", "empty_file"),
    (b"null", "p.json", "invalid_type"),
    (b'"plan"', "p.json", "invalid_type"),
    (b"[" * 100_000 + b"]" * 100_000, "p.json", "invalid_json"),  # nested past the recursion limit
    (b'{"units": "mm", "walls": ' + b"[" * 5000 + b"]" * 5000 + b"}", "p.json", "invalid_json"),
    (b'{"units": "mm", "units": "m"}', "p.json", "duplicate_key"),
    (b" " * (17 * 1024 * 1024), "p.json", "file_too_large"),
    ('{"name": "M\u00e4uer"}'.encode("latin-1"), "p.json", "invalid_json"),
    (b"{}", "p.txt", "unsupported_format"),
    (b"{}", "plan", "unsupported_format"),
])
def test_unreadable_files(data: bytes, filename: str, code: str) -> None:
    with pytest.raises(ImportError_) as info:
        read_plan_bytes(data, filename)
    assert info.value.code == code
    assert isinstance(info.value, PlanError)


def test_duplicate_key_names_its_path() -> None:
    data = b'{"units": "mm", "walls": [{"id": "W1"}, {"id": "W2", "height": 1, "height": 2}]}'
    with pytest.raises(ImportError_) as info:
        read_plan_bytes(data, "p.json")
    assert (info.value.code, info.value.path) == ("duplicate_key", "walls[1].height")


def test_json_size_limit_is_an_option() -> None:
    data = json.dumps(ISSUE_EXAMPLE).encode()
    with pytest.raises(ImportError_) as info:
        read_plan_bytes(data, "p.json", max_bytes=100)
    assert info.value.code == "file_too_large"
    assert read_plan_bytes(data, "p.json", max_bytes=len(data)).plan == ISSUE_EXAMPLE


@pytest.mark.parametrize("name", ["dir.json", "missing.json"])
def test_unreadable_paths_are_import_errors(tmp_path, name: str) -> None:
    (tmp_path / "dir.json").mkdir()
    with pytest.raises(ImportError_) as info:
        read_plan_file(tmp_path / name)
    assert info.value.code == "file_not_readable"


def test_missing_file_is_an_import_error(tmp_path) -> None:
    with pytest.raises(ImportError_) as info:
        read_plan_file(tmp_path / "nope.json")
    assert info.value.code == "file_not_readable"


# -- property: random valid rectangular-wall plans parse, and mm/m agree --------------------------

@settings(max_examples=40, deadline=None, derandomize=True)
@given(
    length=st.floats(min_value=300, max_value=20000),
    height=st.floats(min_value=100, max_value=3000),
    yaw=st.floats(min_value=-math.pi, max_value=math.pi),
    x0=st.floats(min_value=-1e4, max_value=1e4),
)
def test_random_walls_convert_consistently(length: float, height: float, yaw: float, x0: float) -> None:
    d = doc()
    d["walls"][0].update(start=[x0, 0], end=[x0 + length * math.cos(yaw), length * math.sin(yaw)], height=height,
                         openings=[])
    plan = parse_plan(d)
    w = plan.walls[0]
    assert w.length == pytest.approx(length / 1000, rel=1e-9)
    assert w.height == pytest.approx(height / 1000, rel=1e-12)
    assert math.hypot(*w.direction) == pytest.approx(1.0)
    assert isinstance(plan, WallPlan)
