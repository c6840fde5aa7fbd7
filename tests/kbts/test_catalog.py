"""The materials catalogue: seed data, lookups, the database round trip and the CLI."""
from __future__ import annotations

import json
import sqlite3

import pytest
from typer.testing import CliRunner

from kbts.catalog import Catalog
from kbts.catalog.db import CatalogBase, load_catalog, seed_database
from kbts.errors import CatalogError

TOL_MM = 0.05e-3  # 0.05 mm [m]

REQUIRED_BRICKS = {
    # id: (length, width, height) [mm] from the standards named in the seed file
    "uk-215x102.5x65": (215, 102.5, 65),
    "de-nf-240x115x71": (240, 115, 71),
    "de-df-240x115x52": (240, 115, 52),
    "us-modular-194x92x57": (193.7, 92.1, 57.2),  # 7 5/8 x 3 5/8 x 2 1/4 in
    "block-440x215x100": (440, 100, 215),  # as laid: 100 mm leaf, 215 mm course
}


@pytest.fixture(scope="module")
def seed() -> Catalog:
    return Catalog.from_seed()


def test_seed_has_the_standard_formats_with_sources(seed: Catalog) -> None:
    for bid, dims in REQUIRED_BRICKS.items():
        b = seed.brick(bid)
        assert (b.length, b.width, b.height) == pytest.approx(tuple(d * 1e-3 for d in dims), abs=TOL_MM)
        assert b.source.strip() and 0 < b.min_cut_fraction <= 0.5
        # masses are physical: gross density between 1000 and 2500 kg/m3
        assert 1000 < b.mass / b.volume < 2500, bid
    assert 2.0 < seed.brick("uk-215x102.5x65").mass < 3.5
    assert {"m2", "m4", "m6", "m12", "thin-bed"} <= set(seed.mortars)
    assert "euro-1200x800" in seed.pallets
    for kind in ("mortars", "pallets", "lintels"):
        for item in getattr(seed, kind).values():
            assert item.source.strip(), item.id


def test_us_modular_is_the_inch_size(seed: Catalog) -> None:
    b = seed.brick("us-modular-194x92x57")
    assert (b.length, b.width, b.height) == pytest.approx((7.625 * 0.0254, 3.625 * 0.0254, 2.25 * 0.0254), abs=0.1e-3)


def test_euro_pallet_is_the_standard_footprint_and_its_pattern_fits(seed: Catalog) -> None:
    p = seed.pallet("euro-1200x800")
    assert (p.length, p.width, p.height) == pytest.approx((1.2, 0.8, 0.144))
    for pt in seed.pallets.values():
        b = seed.brick(pt.brick)
        along_x, along_y = (b.length, b.width) if pt.brick_orientation == "length_x" else (b.width, b.length)
        assert pt.columns * pt.slot_pitch_x <= pt.length + 1e-9, pt.id
        assert pt.rows * pt.slot_pitch_y <= pt.width + 1e-9, pt.id
        assert along_x < pt.slot_pitch_x and along_y < pt.slot_pitch_y, pt.id
        assert pt.layer_height == pytest.approx(b.height), pt.id
        assert pt.capacity * b.mass < 1500, pt.id  # within a EUR pallet's working load [kg]


def test_mortar_ranges_are_ordered(seed: Catalog) -> None:
    for m in seed.mortars.values():
        assert 0 <= m.bed_joint_min < m.bed_joint_max and 0 <= m.head_joint_min < m.head_joint_max
        assert 1000 < m.density < 2500 and m.open_time_s > 0
    m4 = seed.mortar("m4")
    assert m4.bed_joint_min <= 0.010 <= m4.bed_joint_max


def test_lookups_say_did_you_mean(seed: Catalog) -> None:
    with pytest.raises(CatalogError, match="did you mean 'uk-215x102.5x65'"):
        seed.brick("uk-215x102x65")
    with pytest.raises(CatalogError, match="did you mean 'm4'"):
        seed.mortar("m44")
    with pytest.raises(CatalogError, match="euro-1200x800"):
        seed.pallet("eur-1200x800")
    with pytest.raises(CatalogError) as info:
        seed.brick("zzz")
    assert info.value.code == "unknown_brick"


@pytest.mark.parametrize("span,width,course_height,expect", [
    (0.9, 0.1025, 0.065, "uk-pc-100x65-1200"),  # 900 + 2 x 100 bearing = 1100 -> 1200 long
    (1.0, 0.1025, 0.065, "uk-pc-100x65-1200"),  # exactly 1200 - 2 x 100
    (1.01, 0.1025, 0.065, "uk-pc-100x65-1500"),
    (1.8, 0.1025, 0.065, "uk-pc-100x65-2100"),  # >1800 long needs 150 bearing: 1800 + 300 = 2100
    (0.9, 0.215, 0.065, "uk-pc-215x65-1200"),
    (0.9, 0.100, 0.215, "uk-pc-100x215-1200"),  # blockwork gets the block-course lintel
    (0.9, 0.115, 0.071, "de-flachsturz-115x71-1250"),  # 900 + 2 x 115 = 1130 -> 1250
    (0.9, 0.0921, 0.0572, "us-angle-89x89-1219"),  # 900 + 2 x 102 = 1104 -> 4 ft
])
def test_lintel_for_gives_minimum_bearing_both_sides(seed: Catalog, span, width, course_height, expect) -> None:
    lt = seed.lintel_for(span, width, course_height=course_height)
    assert lt.id == expect
    assert lt.length >= span + 2 * lt.min_bearing - 1e-9
    assert 0.100 <= lt.min_bearing <= 0.150


def test_lintel_for_too_wide_an_opening(seed: Catalog) -> None:
    with pytest.raises(CatalogError, match="no lintel") as info:
        seed.lintel_for(6.0, 0.1025)
    assert info.value.code == "no_lintel"
    with pytest.raises(CatalogError, match="widths"):
        seed.lintel_for(1.0, 0.5)


def test_pallet_for_brick(seed: Catalog) -> None:
    for bid in REQUIRED_BRICKS:
        assert seed.pallet_for(bid).brick == bid


def test_seed_dir_json_and_yaml(tmp_path) -> None:
    (tmp_path / "a.json").write_text(json.dumps({"bricks": [{
        "id": "x", "name": "X", "length_mm": 200, "width_mm": 100, "height_mm": 50, "mass_kg": 2,
        "tolerance_mm": 3, "source": "test"}]}))
    (tmp_path / "b.yaml").write_text("mortars:\n  - {id: y, name: Y, bed_joint_min_mm: 6, bed_joint_max_mm: 15,"
                                     " head_joint_min_mm: 6, head_joint_max_mm: 15, density_kg_m3: 1800,"
                                     " open_time_s: 600, source: test}\n")
    c = Catalog.from_seed(tmp_path)
    assert c.brick("x").length == pytest.approx(0.2) and c.mortar("y").bed_joint_max == pytest.approx(0.015)


def test_bad_seed_record_is_a_catalog_error(tmp_path) -> None:
    (tmp_path / "a.yaml").write_text("bricks:\n  - {id: x, name: X}\n")
    with pytest.raises(CatalogError, match="length_mm"):
        Catalog.from_seed(tmp_path)
    (tmp_path / "a.yaml").write_text("bricks: [{id: x}]\nmortars: 3\n")
    with pytest.raises(CatalogError, match="must be a list"):
        Catalog.from_seed(tmp_path)


# -- database --------------------------------------------------------------------------------

def test_seed_database_is_idempotent_and_round_trips(tmp_path, seed: Catalog) -> None:
    url = f"sqlite:///{tmp_path / 'sub' / 'cat.db'}"
    first = seed_database(url)
    second = seed_database(url)
    assert first == second and first["bricks"] == len(seed.bricks) and first["lintels"] == len(seed.lintels)
    con = sqlite3.connect(tmp_path / "sub" / "cat.db")
    try:
        counts = {t: con.execute(f"select count(*) from {t}").fetchone()[0] for t in CatalogBase.metadata.tables}
    finally:
        con.close()
    assert counts["catalog_bricks"] == len(seed.bricks) and counts["catalog_rules"] == len(seed.rules)
    assert load_catalog(url) == seed


def test_user_rows_survive_reseeding(tmp_path, seed: Catalog) -> None:
    db = tmp_path / "cat.db"
    url = f"sqlite:///{db}"
    seed_database(url)
    con = sqlite3.connect(db)
    con.execute("insert into catalog_bricks values ('my-brick', 'Mine', 0.2, 0.1, 0.05, 2.0, 0.003, 0.25, 'site')")
    con.execute("update catalog_bricks set mass = 9.9 where id = 'uk-215x102.5x65'")
    con.commit()
    con.close()
    seed_database(url)
    c = load_catalog(url)
    assert "my-brick" in c.bricks
    assert c.brick("uk-215x102.5x65").mass == seed.brick("uk-215x102.5x65").mass  # seed rows restored


def test_load_catalog_without_tables(tmp_path) -> None:
    with pytest.raises(CatalogError, match="materials load"):
        load_catalog(f"sqlite:///{tmp_path / 'missing.db'}")
    assert not (tmp_path / "missing.db").exists()
    sqlite3.connect(tmp_path / "empty.db").close()
    with pytest.raises(CatalogError, match="materials load"):
        load_catalog(f"sqlite:///{tmp_path / 'empty.db'}")


# -- CLI -------------------------------------------------------------------------------------------

@pytest.fixture()
def cli():
    from service.cli import app

    return app


def test_materials_cli_load_and_list(tmp_path, cli) -> None:
    url = f"sqlite:///{tmp_path / 'cli.db'}"
    runner = CliRunner()
    for _ in range(2):  # idempotent
        r = runner.invoke(cli, ["materials", "load", "--database-url", url])
        assert r.exit_code == 0, r.output
        assert f"{len(Catalog.from_seed().bricks)} bricks" in r.output  # the seed grows (issue 14)
    r = runner.invoke(cli, ["materials", "list", "--kind", "bricks", "--database-url", url])
    assert r.exit_code == 0, r.output
    assert "de-nf-240x115x71" in r.output and "Mortar" not in r.output
    r = runner.invoke(cli, ["materials", "list", "--database-url", url])
    assert r.exit_code == 0 and "euro-1200x800" in r.output and "m4" in r.output


def test_materials_cli_uses_settings_url(tmp_path, cli, monkeypatch) -> None:
    from service.settings import get_settings

    db = tmp_path / "env.db"
    monkeypatch.setenv("DATABASE_URL", f"sqlite:///{db}")
    get_settings.cache_clear()
    try:
        r = CliRunner().invoke(cli, ["materials", "load"])
        assert r.exit_code == 0, r.output
        assert db.exists()
    finally:
        get_settings.cache_clear()


def test_materials_cli_error_exit_2(tmp_path, cli) -> None:
    r = CliRunner().invoke(cli, ["materials", "list", "--database-url", f"sqlite:///{tmp_path / 'none.db'}"])
    assert r.exit_code == 2
    assert "materials load" in r.output and "Traceback" not in r.output


def test_schema_cli_prints_json_schema(cli) -> None:
    r = CliRunner().invoke(cli, ["schema"])
    assert r.exit_code == 0
    s = json.loads(r.output)
    assert s["$id"] == "wallbuilder/plan@1" and "Wall" in s["$defs"]
