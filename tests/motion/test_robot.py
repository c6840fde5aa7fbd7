"""The robot description loads, is complete, and every invalid field is named in the error."""
from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import yaml

from motion.errors import RobotDescriptionError
from motion.robot import DEFAULT_PATH, load_robot, parse_robot


@pytest.fixture(scope="module")
def doc() -> dict:
    return yaml.safe_load(DEFAULT_PATH.read_text(encoding="utf-8"))


def test_default_robot_loads_complete() -> None:
    r = load_robot()
    a = r.arm
    assert a.joint_limits.shape == (5, 2)
    assert math.isclose(a.k, (a.L + a.l) / a.l)
    assert np.all(a.v_max > 0) and np.all(a.a_max > 0) and np.all(a.j_max > 0)
    assert np.all(a.resolution > 0) and np.all(a.resolution < 1e-4)
    assert 1.4 <= r.platform.length <= 1.8 and 1.0 <= r.platform.width <= 1.4
    assert len(r.platform.driven_wheels) == 2 and r.platform.encoder_wheel.driven is False
    (x1, y1), (x2, y2) = (w.position for w in r.platform.driven_wheels)
    assert x1 * x2 < 0 and y1 * y2 < 0  # diagonal
    assert r.leveling.positions.shape == (4, 2) and len(r.leveling.inclinometers) == 2
    assert set(r.drives) >= {"keb", "ls600"}
    assert r.drives["keb"].control == "vector" and r.drives["ls600"].control == "v_f"
    assert r.drives["ls600"].reference_bits < r.drives["keb"].reference_bits
    assert r.control.servo_period == 0.001
    assert {g: len(v.axes) for g, v in r.control.groups.items()} == {"arm": 5, "vehicle": 3, "leveling": 4}
    assert r.sensors.laser.mount_height > 0
    assert r.gripper.opening_max > r.gripper.opening_min


@pytest.mark.parametrize(
    "mutate, path",
    [
        (lambda d: d["arm"]["joints"][2].__setitem__("v_max", -1.0), "arm.joints[2].v_max"),
        (lambda d: d["arm"]["joints"][1].__setitem__("max", -0.5), "arm.joints[1].max"),
        (lambda d: d["arm"]["linkage"].pop("l"), "arm.linkage.l"),
        (lambda d: d["arm"]["joints"][0].__setitem__("drive", "siemens"), "arm.joints[0].drive"),
        (lambda d: d["platform"].__setitem__("mass", "heavy"), "platform.mass"),
        (lambda d: d["platform"]["wheels"].__setitem__("driven", ["front_left", "front_right"]), "platform.wheels.driven"),
        (lambda d: d["leveling"]["actuators"].pop("rear_left"), "leveling.actuators"),
        (lambda d: d["control"]["groups"]["arm"].__setitem__("kp", [1.0, 2.0]), "control.groups.arm.kp"),
        (lambda d: d["drives"].pop("ls600"), "drives.ls600"),
        (lambda d: d["sensors"]["laser"].pop("max_range"), "sensors.laser.max_range"),
        (lambda d: d["gripper"].__setitem__("opening_max", 0.01), "gripper.opening_max"),
        (lambda d: d["arm"]["linkage"].__setitem__("l", 0.2), "arm.joints[1].max"),  # stretched
        # a list where a wheel name belongs was a TypeError (unhashable list)
        (lambda d: d["platform"]["wheels"]["driven"].__setitem__(0, [1]), "platform.wheels.driven[0]"),
        (lambda d: d["platform"]["wheels"]["loose"].__setitem__(1, [1]), "platform.wheels.loose[1]"),
        (lambda d: d["platform"]["wheels"].__setitem__("loose", 5), "platform.wheels.loose"),
    ],
)
def test_invalid_field_is_named(doc: dict, mutate, path: str) -> None:
    bad = copy.deepcopy(doc)
    mutate(bad)
    with pytest.raises(RobotDescriptionError) as info:
        parse_robot(bad)
    assert info.value.path == path, str(info.value)


def _leaves(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, path + (i,))
    else:
        yield path


@pytest.mark.parametrize("kind", ["text", "nan", "null", "list", "delete"])
def test_every_broken_field_is_a_description_error_in_its_section(doc: dict, kind: str) -> None:
    """Sweep: each leaf of the description in turn replaced (or removed); loading either
    still succeeds (the value was optional or still valid) or names a field of that section."""
    value = {"text": "abc", "nan": float("nan"), "null": None, "list": [1]}.get(kind)
    for path in _leaves(doc):
        bad = copy.deepcopy(doc)
        cur = bad
        for p in path[:-1]:
            cur = cur[p]
        if kind == "delete":
            if isinstance(path[-1], int):
                continue
            del cur[path[-1]]
        else:
            cur[path[-1]] = value
        try:
            parse_robot(bad)
        except RobotDescriptionError as exc:
            assert exc.path and exc.path.split(".")[0].split("[")[0] == path[0], (path, exc.path, exc.message)


def test_unreadable_and_invalid_yaml(tmp_path) -> None:
    with pytest.raises(RobotDescriptionError):
        load_robot(tmp_path / "missing.yaml")
    with pytest.raises(RobotDescriptionError):
        load_robot(tmp_path)  # a directory
    p = tmp_path / "bad.yaml"
    p.write_text("arm: [1, 2\n")
    with pytest.raises(RobotDescriptionError) as info:
        load_robot(p)
    assert "\n" not in str(info.value) and "line 2" in str(info.value)
    p.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(RobotDescriptionError, match="UTF-8"):
        load_robot(p)
    for text in ("", "[1, 2]", "just text"):
        p.write_text(text)
        with pytest.raises(RobotDescriptionError):
            load_robot(p)


def test_mortar_applicator_mounts(doc: dict) -> None:
    """The applicator's deck mounts (issue 18): the default is the brick cycle's long-standing
    mortar station; a description without the section has that one mount; bad mounts name the
    field."""
    from motion.pickplace import CycleParams

    r = parse_robot(copy.deepcopy(doc))
    app = r.mortar_applicator
    assert set(app.mounts) >= {"right", "left", "front_left", "front_right"}
    assert np.allclose(app.in_arm_frame(app.default, r.platform.arm_base), CycleParams().mortar_station)
    assert r.leveling.arm_may_move is True
    bare = copy.deepcopy(doc)
    del bare["mortar_applicator"]
    bare["leveling"].pop("arm_moves_while_levelling")
    r0 = parse_robot(bare)
    assert list(r0.mortar_applicator.mounts) == ["right"] and r0.leveling.arm_may_move is False
    # the applicator's body: the description's, else the default box
    assert np.allclose(app.body, doc["mortar_applicator"]["body"]) and app.body_gap == pytest.approx(
        doc["mortar_applicator"]["body_gap"])
    assert np.allclose(r0.mortar_applicator.body, (0.10, 0.20, 0.25))
    for mutate, path in ((lambda d: d["mortar_applicator"].update(default="top"), "mortar_applicator.default"),
                         (lambda d: d["mortar_applicator"]["mounts"].update(left=[0.1, 0.7]),
                          "mortar_applicator.mounts.left"),
                         (lambda d: d["mortar_applicator"].update(body=[0.1, 0.2]), "mortar_applicator.body"),
                         (lambda d: d["mortar_applicator"].update(body=[0.1, -0.2, 0.25]), "mortar_applicator.body[1]"),
                         (lambda d: d["mortar_applicator"].update(body_gap="5 mm"), "mortar_applicator.body_gap"),
                         (lambda d: d["leveling"].update(arm_moves_while_levelling="yes"),
                          "leveling.arm_moves_while_levelling")):
        bad = copy.deepcopy(doc)
        mutate(bad)
        with pytest.raises(RobotDescriptionError) as info:
            parse_robot(bad)
        assert info.value.path == path
