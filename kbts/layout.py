"""The layout engine: a validated wall plan to brick placements, lintels and quantities.

Conventions (issue 2 §4; all lengths [m], poses in the site frame, yaw [rad] about z):

- A wall is its centre line ``start`` -> ``end``; its masonry runs end to end, so n bricks in a
  course occupy n*l + (n-1)*j (l brick length, j head joint).
- Course k (1 = lowest) has a bed joint under it: its bricks' centres are at
  ``z = base_z + bed + (k-1)*(h + bed) + h/2``. The number of courses is the wall height over
  (h + bed), rounded, so the top of the last course is within half a course of the height;
  ``built_height`` reports it.
- Bonds (:mod:`kbts.bond`): at a free wall start, odd courses of stretcher bond begin with a full
  brick and even ones with a half brick.
- A length that is not a whole number of bricks first has its head joints adjusted within
  ``head_joint_tolerance``; otherwise cut bricks fill it, never shorter than
  ``min_cut_fraction`` of a brick (the brick type's value, or :class:`LayoutOptions`).
- Openings and lintels: :mod:`kbts.openings`; junctions: :mod:`kbts.junctions`; the grid fill
  and its repairs: :mod:`kbts.fill` (consecutive courses keep their perpends at least a quarter
  brick apart); supports and build order: :mod:`kbts.sequence`.

Collinear walls that share an end are laid as one *run*; every brick belongs to the wall that
holds its centre. A run bonded at both ends lays each end on its own bond grid (whole quoins) and
lets the two grids meet at one column, inside its widest opening if it has one.

Where the bond rules cannot all be met (quarter-lap bonds - English, Flemish, header - off their
module, header-bond junctions), the layout is still built without overlaps and fully supported
and every place that breaks a rule is listed in ``Layout.warnings``.
"""
from __future__ import annotations

import dataclasses
import functools
import logging

import numpy as np

from kbts.bond_bands import check_junctions as check_band_junctions
from kbts.brick_estimate import check_size, estimate_bricks  # noqa: F401 (re-exported)
from kbts.catalog.rules import resolve_masonry
from kbts.layout_setout import lay_with_tees
from kbts.errors import CatalogError, LayoutError
from kbts.gauge import plan_levels
from kbts.gauge_tied import common_gauge
from kbts.junctions import WallGeom, check_footprints, find_junctions
from kbts.layout_model import BrickTable, Layout, LayoutOptions, Lintel, WallInfo
from kbts.layout_tables import bricks_table, count_quantities, placed_lintels, wall_infos
from kbts.layout_lap_search import stale_notes
from kbts.masonry_checks import built_openings, check_laps, lift_days, lifts, movement_joints, slenderness
from kbts.openings import LintelPlacement
from kbts.run_context import course_pitch, make_ctx, n_courses
from kbts.run_corners import choose_tee_parity, english_corners
from kbts.sequence import build_sequence
from kbts.skew import support_fractions
from kbts.wall_ties import lay_ties
from kbts.wall_ties import quantities as tie_quantities
from motion.progress import check_cancel, report

log = logging.getLogger(__name__)

__all__ = ["BrickTable", "Layout", "LayoutOptions", "Lintel", "WallInfo", "estimate_bricks", "layout_plan"]


def _wall_geoms(plan, catalog) -> tuple[list[WallGeom], list]:
    geoms, bricks = [], []
    for i, w in enumerate(plan.walls):
        try:
            b = catalog.brick(w.brick)
        except CatalogError as exc:
            raise LayoutError(exc.message, code="unknown_brick", path=f"walls[{i}].brick") from None
        bricks.append(b)
        key = (w.brick, w.bond, round(w.thickness, 6), round(w.base_z, 6), round(w.bed_joint, 6),
               round(w.head_joint, 6), round(w.head_joint_tolerance, 6), round(course_pitch(w, b) * 1e6))
        geoms.append(WallGeom(i, w.id, tuple(w.start), tuple(w.end), w.thickness, key,
                              (round(w.base_z, 6), round(b.height, 6), round(w.bed_joint, 6)),
                              w.base_z, w.base_z + w.height, w.head_joint, b.min_cut_fraction * b.length))
    return geoms, bricks


def layout_plan(plan, catalog, progress=None, cancel=None, options: LayoutOptions | None = None) -> Layout:
    """Lay out every wall of ``plan`` (a :class:`kbts.spec.WallPlan`) with bricks and lintels of
    ``catalog``. Raises :class:`kbts.errors.LayoutError` (with the plan path) for plans that are
    valid but cannot be built as drawn."""
    options = options or LayoutOptions()
    warnings: list[str] = []
    report(progress, "layout: junctions", 0, 0)
    geoms, bricks = _wall_geoms(plan, catalog)
    check_size(plan, catalog, bricks, options.max_bricks)
    junc = find_junctions(geoms)
    check_footprints(geoms, junc)
    check_band_junctions(plan, junc, bricks)
    shifts, outer = english_corners(plan, junc, bricks)
    # head-joint range of each mortar [m]: the joint adjustment stays inside it
    joints = {m.id: (m.head_joint_min, m.head_joint_max) for m in catalog.mortars.values()}
    masonry = masonry_rules = functools.lru_cache(maxsize=None)(lambda b, m: resolve_masonry(catalog, b, m))
    levels, gauge_info = plan_levels(plan, catalog, bricks, junc, masonry, n_courses)
    # the leaves of a cavity wall on one rod, so that their joints meet at the ties
    gauge_info += common_gauge(plan, catalog, bricks, junc, masonry, n_courses, levels)
    ctxs = [make_ctx(plan, bricks, junc, r, options, shifts, outer, joints, masonry, levels) for r in range(len(junc.runs))]
    for _ in range(3):  # stems' anchors depend on the runs they meet: settle in a few passes
        if not choose_tee_parity(junc, ctxs):
            break
        ctxs = [make_ctx(plan, bricks, junc, r, options, shifts, outer, joints, masonry, levels) for r in range(len(junc.runs))]
    lintels: list[LintelPlacement] = []
    for r, ctx in enumerate(ctxs):
        check_cancel(cancel, "layout")
        report(progress, "layout: courses", r, len(ctxs))
        # from its ends, or from its reveals where that laps better (kbts.layout_setout)
        # header bond: three-quarter bats at stop ends (kbts.stop_ends.bat_ends); perpends still
        # under the EN lap: their courses re-laid whole where that brings them to it
        ctxs[r], lts, warns, relaid = lay_with_tees(plan, catalog, ctx, options, junc, functools.partial(
            make_ctx, plan, bricks, junc, r, options, shifts, outer, joints, masonry, levels))
        if relaid:  # (the fill's notes on those courses describe pieces no longer laid)
            warns = stale_notes(plan, ctxs[r], relaid, warns, junc, lts, options.perpend_lap_fraction * ctxs[r].l)
        lintels.extend(lts)
        warnings.extend(warns)
    report(progress, "layout: courses", len(ctxs), len(ctxs))
    check_cancel(cancel, "layout")
    table_cols = bricks_table(plan, ctxs, junc)
    lint = placed_lintels(plan, ctxs, lintels)
    report(progress, "layout: sequence", 0, 1)
    item_run = np.concatenate((np.asarray(table_cols["run"]), [lt.run for lt in lint])).astype(np.int64)
    z = np.concatenate((table_cols["z"], [lt.z for lt in lint]))
    half = np.concatenate((table_cols["height"], [lt.height for lt in lint])) / 2
    item_lift, lift_info = lifts(item_run, z - half, z + half, ctxs)
    bricks_t, lint = build_sequence(table_cols, lint, junc, item_lift)
    if bricks_t.cut is not None and len(bricks_t):  # pieces cut on the skew: supports on their outlines
        bricks_t = dataclasses.replace(bricks_t, support_fraction=support_fractions(bricks_t))
    report(progress, "layout: sequence", 1, 1)
    weak = np.flatnonzero((bricks_t.course > 1) & (bricks_t.support_fraction < 0.5 - 1e-9))
    if len(weak):
        warnings.append(f"{len(weak)} bricks rest on less than half of their bed (first: {bricks_t.id[weak[0]]})")
    laid = set(np.unique(bricks_t.wall).tolist()) if len(bricks_t) else set()
    for w in plan.walls:
        if w.id not in laid:
            warnings.append(f"wall {w.id!r} has no bricks (its openings, or the walls it joins, take all of it)")
    masonry = {"rules": sorted({rid for c in ctxs if c.rules is not None for rid in c.rules.rules_used()})}
    masonry.update(check_laps(plan, ctxs, bricks_t, lint, warnings))
    masonry["openings"] = built_openings(plan, ctxs, warnings)
    masonry["gauge"] = gauge_info
    masonry["lift"] = {**lift_info, "days": lift_days(bricks_t, lint)} if lift_info else {}
    masonry["movement_joints"] = movement_joints(plan, ctxs, warnings)
    masonry["slenderness"] = slenderness(plan, ctxs, junc, warnings)
    walls = wall_infos(plan, bricks, junc, ctxs)
    built = {w.id: round(w.built_height, 6) for w in walls}
    quantities = count_quantities(plan, catalog, bricks_t, lint, ctxs)
    ties, masonry["wall_ties"] = lay_ties(plan, bricks_t, walls, junc.runs, ctxs, masonry_rules, warnings,
                                          gauge_info)
    if ties or masonry["wall_ties"]:
        quantities["wall_ties"] = tie_quantities(ties)
    log.info("laid out %d bricks and %d lintels in %d walls", len(bricks_t), len(lint), len(plan.walls))
    return Layout(bricks_t, lint, quantities, built, warnings, walls, junc.runs, plan.name, masonry, ties)
