"""Clearing free motions against the time-optimal bound of their path (issue 18, session 13).

Runs :mod:`benchmarks.bench_across_lift` (the garden's S2 top-course bricks picked from the
pallet across the wall, their transfers over the wall) and records every free motion that
had to keep above the masonry (:func:`motion.blend_clear.clear_segment` returning a
held-height motion). Each is then planned again both ways:

- held: the lift rises first to rest, holds, descends last, the whole swing made longer where
  it passes the masonry too early or too late (session 12, ``phased=False``);
- phased: the lift's rise and descent over the swing's own fast segment, which waits only
  where it would reach the masonry before the lift is up (:mod:`motion.blend_phase`; now).

Prints per kind of motion the mean duration of the plain blend (which would cut into the
masonry), held and phased, and the ratio of each to the time-optimal duration of its own joint
path between its end velocities (:func:`motion.cycle_bound.free_motion_bound`, no jerk limit),
plus the worst depth below the floor at every servo sample (<= 0: clear).

Session 14 (the garden with rule free-motion-rises-over-masonry; loaded): 113 clearing motions,
transfers held 2.84 / phased 2.76 s (plain 2.71), ratio to their bound 1.019 mean, 1.057 worst,
21 faster than held, 0 slower, clear at every sample (worst -0.53 mm). The held-height motion
not built where the lift's rise and descent alone make it no shorter
(``blend_clear._held_at_least``): durations unchanged, clear_segment CPU 3.89 -> 3.84 s (0.99):
the held fallback is no longer where the time goes.

Run: ``PYTHONPATH=$PWD .venv/bin/python benchmarks/bench_clearing_motions.py`` (~3 min on this
loaded 2-core machine). No assertions.
"""
from __future__ import annotations

import runpy
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import motion.blend_clear as bc  # noqa: E402
import motion.cycle_blend as cb  # noqa: E402
from motion.blend import segment  # noqa: E402
from motion.cycle_bound import free_motion_bound  # noqa: E402
from motion.robot import load_robot  # noqa: E402

MAX_CASES = 300


def main() -> None:
    arm = load_robot().arm
    cases = []
    orig = cb.clear_segment

    def recording(arm_, a, b, v, am, jm, *, dt, masonry, name="blend", **k):
        tr = orig(arm_, a, b, v, am, jm, dt=dt, masonry=masonry, name=name, **k)
        if masonry is not None and tr.kind == bc.HELD_KIND and len(cases) < MAX_CASES:
            cases.append((name, a, b, np.asarray(v), np.asarray(am), np.asarray(jm), dt, masonry))
        return tr

    cb.clear_segment = recording
    try:
        runpy.run_path(str(ROOT / "benchmarks" / "bench_across_lift.py"), run_name="__main__")
    finally:
        cb.clear_segment = orig
    rows = []
    for name, a, b, v, am, jm, dt, m in cases:
        plain = segment(a, b, v, am, jm, dt=dt)
        held = bc.clear_segment(arm, a, b, v, am, jm, dt=dt, masonry=m, name=name, phased=False)
        fast = bc.clear_segment(arm, a, b, v, am, jm, dt=dt, masonry=m, name=name)
        rows.append((name, plain.duration, held.duration, fast.duration, free_motion_bound(held, v, am),
                     free_motion_bound(fast, v, am), m.violation(arm, held, 1)[0], m.violation(arm, fast, 1)[0]))
    print(f"clearing motions recorded: {len(rows)}")
    print(f"{'motion':15s} {'n':>4s} {'plain':>7s} {'held':>7s} {'phased':>7s} {'held/bound':>11s} "
          f"{'phased/bound':>13s} {'max held/b':>11s} {'max phased/b':>13s}")
    for kind in ("return", "transfer", "transfer_place", "all"):
        r = np.array([x[1:] for x in rows if kind in ("all", x[0])], float)
        if not len(r):
            continue
        rh, rf = r[:, 1] / r[:, 3], r[:, 2] / r[:, 4]
        print(f"{kind:15s} {len(r):4d} {r[:, 0].mean():7.3f} {r[:, 1].mean():7.3f} {r[:, 2].mean():7.3f} "
              f"{rh.mean():11.3f} {rf.mean():13.3f} {rh.max():11.3f} {rf.max():13.3f}")
    if rows:
        r = np.array([x[1:] for x in rows], float)
        print(f"faster than held: {int((r[:, 2] < r[:, 1] - 1e-3).sum())}, slower: "
              f"{int((r[:, 2] > r[:, 1] + 1e-3).sum())}; worst depth below the floor held "
              f"{1e3 * r[:, 5].max():+.2f} mm, phased {1e3 * r[:, 6].max():+.2f} mm (<= 0: clear)")
    # session 14: the held-height motion is not built where it cannot be shorter than the phased
    # one (blend_clear._held_at_least); before, both were built wherever the phased one was slower
    # than the plain blend
    import math  # noqa: PLC0415
    import time  # noqa: PLC0415

    def run(skip: bool):
        keep = bc._held_at_least
        if not skip:
            bc._held_at_least = lambda *a, **k: -math.inf
        try:
            t0 = time.process_time()
            out = [bc.clear_segment(arm, a, b, v, am, jm, dt=dt, masonry=m, name=name)
                   for name, a, b, v, am, jm, dt, m in cases]
            return time.process_time() - t0, out
        finally:
            bc._held_at_least = keep

    if cases:
        (t_both, both), (t_skip, skip) = run(False), run(True)
        for _ in range(2):  # (the least of three alternating runs: this machine is shared)
            t_both, t_skip = min(t_both, run(False)[0]), min(t_skip, run(True)[0])
        d = np.array([y.duration - x.duration for x, y in zip(both, skip)])
        depth = max(m.violation(arm, y, 1)[0] for y, (*_, m) in zip(skip, cases))
        print(f"clear_segment over the {len(cases)} motions: CPU {t_both:.2f} s (both built) -> {t_skip:.2f} s "
              f"(held not built where it cannot be shorter), ratio {t_skip / max(t_both, 1e-9):.2f}; durations "
              f"changed {int((np.abs(d) > 1e-6).sum())} (max {d.max(initial=0.0):+.4f} s), worst depth "
              f"{1e3 * depth:+.2f} mm")


if __name__ == "__main__":
    main()
