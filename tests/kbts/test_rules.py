"""Technology rules: resolution by specificity, provenance of every parameter, derived values."""
from __future__ import annotations

import dataclasses
import math
import shutil

import pytest

from kbts.catalog import DEFAULT_SEED_DIR, Catalog, TechnologyRule
from kbts.catalog.db import load_catalog, seed_database
from kbts.errors import CatalogError, RuleError
from kbts.catalog.rules import G, PHASES, RuleResolver, resolve_rules, validate_rules

UK, BLOCK, NF = "uk-215x102.5x65", "block-440x215x100", "de-nf-240x115x71"
TOL = 1e-12


@pytest.fixture(scope="module")
def cat() -> Catalog:
    return Catalog.from_seed()


def _with_rules(cat: Catalog, *extra: TechnologyRule, drop: tuple[str, ...] = ()) -> Catalog:
    rules = {k: v for k, v in cat.rules.items() if k not in drop}
    rules.update({r.id: r for r in extra})
    return dataclasses.replace(cat, rules=rules)


def test_seed_rules_are_valid_and_cover_every_seed_material(cat: Catalog) -> None:
    validate_rules(cat)
    for b in cat.bricks:
        for m in cat.mortars:
            p = resolve_rules(cat, b, m)
            for name, param in p.params().items():
                for ref in (param.rule, *param.via):
                    kind, _, ident = ref.partition(":")
                    ok = ref in cat.rules or (kind == "brick" and ident == b) or (kind == "mortar" and ident == m)
                    assert ok, f"{b}/{m}: {name} names {ref!r}, which is neither a rule nor this brick/mortar"


def test_every_seed_rule_has_a_source(cat: Catalog) -> None:
    assert len(cat.rules) >= 5
    for r in cat.rules.values():
        assert r.source.strip() and r.parameters, r.id


@pytest.mark.parametrize("brick,mortar,expect", [
    (UK, "m4", "motion-default"),  # no specific rule
    (UK, "thin-bed", "mortar-pass-thin-bed"),  # mortar rule beats the default
    (BLOCK, "m4", "block-handling"),  # brick rule beats the default
    (BLOCK, "thin-bed", "block-thin-bed"),  # brick + mortar rule beats both
])
def test_most_specific_rule_sets_approach_height(cat: Catalog, brick: str, mortar: str, expect: str) -> None:
    p = resolve_rules(cat, brick, mortar)
    assert p.approach_height.rule == expect
    assert p.approach_height.value == cat.rules[expect].parameters["approach_height"]
    assert p.approach_height.unit == "m"


def test_brick_rule_beats_mortar_rule(cat: Catalog) -> None:
    # block-handling (brick) and mortar-pass-thin-bed (mortar) both set place_speed; brick + mortar wins,
    # and without it the brick rule wins over the mortar rule
    c = _with_rules(cat, drop=("block-thin-bed",))
    assert resolve_rules(c, BLOCK, "thin-bed").place_speed.rule == "block-handling"


def test_trajectory_types_per_phase(cat: Catalog) -> None:
    p = resolve_rules(cat, UK, "m4")
    assert p.trajectory("transfer") == "blend"  # motion-default: blended transfers (issue 18)
    for phase in ("mortar", "approach", "place", "retract"):
        assert p.trajectory(phase) == "linear"
    assert set(PHASES) == {"transfer", "mortar", "approach", "place", "retract"}


def test_gripper_values_derive_from_brick_and_rules(cat: Catalog) -> None:
    for bid in (UK, BLOCK):
        b = cat.brick(bid)
        p = resolve_rules(cat, bid, "m4")
        clearance_rule = p.gripper_opening.rule
        assert p.gripper_opening.value == pytest.approx(b.width + cat.rules[clearance_rule].parameters["gripper_clearance"])
        assert f"brick:{bid}" in p.gripper_opening.via
        fr = cat.rules[p.gripper_force.rule].parameters
        expect = fr["grip_safety_factor"] * b.mass * (G + p.cartesian_acceleration.value) / (2 * fr["grip_friction_coefficient"])
        assert p.gripper_force.value == pytest.approx(expect, rel=TOL) and p.gripper_force.unit == "N"
    assert resolve_rules(cat, BLOCK, "m4").gripper_force.value > 4 * resolve_rules(cat, UK, "m4").gripper_force.value


def test_speed_and_acceleration_scale_down_with_payload(cat: Catalog) -> None:
    ps = {b: resolve_rules(cat, b, "m4") for b in cat.bricks}
    scaling = cat.rules["payload-scaling"].parameters
    m_ref, lo = scaling["payload_reference_mass"], scaling["min_scale"]
    by_mass = sorted(ps.values(), key=lambda p: p.payload_mass.value)
    for light, heavy in zip(by_mass, by_mass[1:]):
        assert heavy.speed_scale.value <= light.speed_scale.value
        assert heavy.acceleration_scale.value <= light.acceleration_scale.value
    for b, p in ps.items():
        m = cat.brick(b).mass
        assert p.acceleration_scale.value == pytest.approx(min(1, max(lo, m_ref / m)))
        assert p.speed_scale.value == pytest.approx(min(1, max(lo, math.sqrt(m_ref / m))))
        # (each scaled from the rule that sets it: lines-at-lift-limits' acceleration, motion-default's fraction)
        acc = cat.rules[p.cartesian_acceleration.rule].parameters["cartesian_acceleration"]
        frac = cat.rules[p.transfer_speed_fraction.rule].parameters["transfer_speed_fraction"]
        assert p.cartesian_acceleration.value == pytest.approx(acc * p.acceleration_scale.value)
        assert p.transfer_speed_fraction.value == pytest.approx(frac * p.speed_scale.value)
        assert "payload-scaling" in p.cartesian_acceleration.via
    assert ps[UK].speed_scale.value == 1.0  # a standard brick (2.6 kg < 3 kg) moves at full speed
    assert ps[BLOCK].acceleration_scale.value == lo  # a 13 kg block is clamped to the minimum


def test_mortar_pass_and_open_time(cat: Catalog) -> None:
    p = resolve_rules(cat, UK, "thin-bed")
    assert p.mortar_pass_length.value == pytest.approx(0.215 + 0.010)
    assert p.mortar_pass_speed.value == 0.05 and p.mortar_pass_speed.rule == "mortar-pass-thin-bed"
    assert resolve_rules(cat, UK, "m12").mortar_pass_speed.rule == "mortar-pass-m12"
    for m in cat.mortars.values():
        q = resolve_rules(cat, UK, m.id)
        assert q.mortar_open_time.value == pytest.approx(m.open_time_s) and q.mortar_open_time.rule == "open-time"
        assert q.mortar_open_time.via == (f"mortar:{m.id}",)


def test_changing_a_rule_changes_the_parameter(cat: Catalog) -> None:
    hot = TechnologyRule(id="hot-weather", name="Hot day", source="site engineer", brick=None, mortar=None,
                         parameters={"open_time_factor": 0.5}, priority=1)
    p = resolve_rules(_with_rules(cat, hot), UK, "m4")
    assert p.mortar_open_time.value == pytest.approx(0.5 * cat.mortar("m4").open_time_s)
    assert p.mortar_open_time.rule == "hot-weather"
    direct = TechnologyRule(id="fixed-force", name="Fixed", source="test", brick=UK, mortar=None,
                            parameters={"gripper_force": 80.0})
    assert resolve_rules(_with_rules(cat, direct), UK, "m4").gripper_force.value == 80.0
    assert resolve_rules(_with_rules(cat, direct), UK, "m4").gripper_force.rule == "fixed-force"


def test_conflicting_rules_of_equal_rank(cat: Catalog) -> None:
    a = TechnologyRule(id="a-rule", name="A", source="t", brick=None, mortar="m4", parameters={"approach_height": 0.2})
    b = TechnologyRule(id="b-rule", name="B", source="t", brick=None, mortar="m4", parameters={"approach_height": 0.3})
    with pytest.raises(RuleError) as info:
        resolve_rules(_with_rules(cat, a, b), UK, "m4")
    assert info.value.code == "rule_conflict" and "a-rule" in info.value.message and "b-rule" in info.value.message
    b2 = dataclasses.replace(b, priority=5)
    assert resolve_rules(_with_rules(cat, a, b2), UK, "m4").approach_height.rule == "b-rule"
    same = dataclasses.replace(b, parameters={"approach_height": 0.2})  # agreeing rules are not a conflict
    assert resolve_rules(_with_rules(cat, a, same), UK, "m4").approach_height.value == 0.2


def test_missing_rule_is_an_error(cat: Catalog) -> None:
    with pytest.raises(RuleError) as info:
        resolve_rules(_with_rules(cat, drop=("motion-default",)), UK, "m4")
    assert info.value.code == "rule_missing" and UK in info.value.message


@pytest.mark.parametrize("params,match", [
    ({"aproach_height": 0.1}, "did you mean 'approach_height'"),
    ({"approach_height": -0.1}, "positive"),
    ({"approach_height": "high"}, "finite number"),
    ({"trajectory_place": "spline"}, "'gear' or 'blend' or 'linear'"),
    ({"pick_offset": [0, 0]}, "3 numbers"),
    ({"transfer_speed_fraction": 1.5}, r"\(0, 1\]"),
])
def test_bad_rule_parameters(cat: Catalog, params: dict, match: str) -> None:
    bad = TechnologyRule(id="bad", name="Bad", source="t", brick=None, mortar=None, parameters=params, priority=9)
    with pytest.raises(RuleError, match=match):
        validate_rules(_with_rules(cat, bad))
    with pytest.raises(RuleError, match=match):
        resolve_rules(_with_rules(cat, bad), UK, "m4")


def test_rule_for_unknown_brick(cat: Catalog) -> None:
    bad = TechnologyRule(id="typo", name="T", source="t", brick="uk-215x102x65", mortar=None, parameters={})
    with pytest.raises(RuleError, match="did you mean 'uk-215x102.5x65'"):
        validate_rules(_with_rules(cat, bad))


def test_unknown_brick_or_mortar(cat: Catalog) -> None:
    with pytest.raises(CatalogError, match="did you mean"):
        resolve_rules(cat, "uk-215", "m4")
    with pytest.raises(CatalogError, match="did you mean 'm4'"):
        resolve_rules(cat, UK, "m-4")


def test_rules_from_database_resolve_the_same(tmp_path, cat: Catalog) -> None:
    url = f"sqlite:///{tmp_path / 'rules.db'}"
    seed_database(url)
    db = load_catalog(url)
    assert db.rules == cat.rules
    for b in (UK, BLOCK, NF):
        for m in ("m4", "thin-bed"):
            assert resolve_rules(db, b, m).to_dict() == resolve_rules(cat, b, m).to_dict()


def test_seeding_rejects_a_bad_rule(tmp_path) -> None:
    seed = tmp_path / "seed"
    shutil.copytree(DEFAULT_SEED_DIR, seed)
    (seed / "zz-bad.yaml").write_text("rules:\n  - {id: bad, source: t, parameters: {place_sped: 0.1}}\n")
    with pytest.raises(RuleError, match="place_speed"):
        seed_database(f"sqlite:///{tmp_path / 'x.db'}", seed)


def test_resolver_caches_and_to_dict(cat: Catalog) -> None:
    r = RuleResolver(cat)
    assert r(UK, "m4") is r(UK, "m4")
    d = r(UK, "m4").to_dict()
    assert d["brick"] == UK and d["parameters"]["approach_height"] == {
        "value": 0.1, "unit": "m", "rule": "motion-default", "via": []}
    used = set(r(UK, "m4").rules_used())
    assert {"motion-default", "payload-scaling", "grip-friction", "open-time", "mortar-pass-general",
            "brick:" + UK, "mortar:m4"} <= used
    assert not any(rid.startswith("block") or rid == "mortar-pass-thin-bed" for rid in used)
