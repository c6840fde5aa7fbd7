"""The batched clearing estimate (the site schedule's speed-up, session 16) returns what the
per-leg computation returns: :func:`motion.blend_clear.leg_floors` the floors of
:meth:`motion.blend_clear.Masonry.floor` leg by leg, :func:`motion.cycle_estimate.clearing_times`
the times of :func:`motion.cycle_estimate.clearing_time`, and
:func:`motion.cycle_estimate.clearing_extras` (both its masonry paths: a plain ``masonry_of``
and the schedule's :class:`kbts.site_schedule._RunMasonry`) the extras of clearing_time leg by
leg."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from motion.blend_clear import Masonry, leg_floors
from motion.cycle_estimate import clearing_extras, clearing_time, clearing_times
from motion.pickplace import CycleParams
from motion.robot import load_robot

ARM = load_robot().arm
SIZE = (0.215, 0.1025, 0.065)


def _wall(rng, n=60):
    """Boxes of a few courses along arcs in the arm's reach, random yaws and sizes."""
    r = rng.uniform(0.3, 1.3, n)
    a = rng.uniform(-1.5, 2.0, n)
    C = np.c_[r * np.cos(a), r * np.sin(a), rng.choice([0.03, 0.1, 0.17, 0.35, 0.6], n)]
    H = 0.5 * np.c_[rng.choice([0.215, 0.1025], n), np.full(n, 0.1025), np.full(n, 0.065)]
    return C, H, rng.uniform(-math.pi, math.pi, n)


def _legs(rng, L):
    ends = np.c_[rng.uniform(-0.6, 1.2, (8 * L, 2)), rng.uniform(-0.3, 0.4, 8 * L), rng.uniform(-1, 1, 8 * L)]
    Q, ok = ARM.inverse_batch(ARM.brick_tool_pose_batch(ends))
    Q = Q[ok][:2 * L]
    assert len(Q) == 2 * L
    return Q[:L], Q[L:]


def test_leg_floors_are_each_legs_masonry_floor():
    rng = np.random.default_rng(11)
    C, H, Y = _wall(rng)
    L, S = 40, 24
    P = np.c_[rng.uniform(-0.5, 1.3, (L * S, 2)), rng.uniform(-0.2, 0.7, L * S)].reshape(L, S, 3)
    P[:5, :, 2] += 2.0  # legs high above everything: the floor_below cut-off leaves them -inf
    yaw = rng.uniform(-math.pi, math.pi, (L, S))
    held = np.c_[rng.choice([0.215, 0.1, 0.3], L), np.full(L, 0.1025), rng.choice([0.065, 0.05], L)]
    laid = rng.random((L, len(C))) < 0.6
    laid[3] = False  # a leg with no masonry
    got = leg_floors(P, yaw, C, H, Y, held, 0.01, 1.0, laid)
    finite = 0
    for l_ in range(L):
        want = Masonry(C[laid[l_]], H[laid[l_]], Y[laid[l_]], tuple(held[l_]), 0.01).floor(P[l_], yaw[l_], 1.0)
        assert np.array_equal(got[l_], want)
        finite += int(np.isfinite(want).sum())
    assert finite > 50  # the floors compared are not all empty
    assert np.isneginf(got[3]).all() and np.isneginf(got[:5]).all()


def test_leg_floors_above_leaves_out_only_legs_under_no_higher_floor():
    """The cull (session 17): a leg keeps -inf only where its full floors are nowhere higher
    than its ``above``; every other leg gets exactly its full floors."""
    rng = np.random.default_rng(12)
    C, H, Y = _wall(rng, 90)
    L, S = 120, 24
    P = np.c_[rng.uniform(-0.5, 1.3, (L * S, 2)), rng.uniform(-0.2, 0.7, L * S)].reshape(L, S, 3)
    yaw = rng.uniform(-math.pi, math.pi, (L, S))
    held = np.c_[rng.choice([0.215, 0.1], L), np.full(L, 0.1025), np.full(L, 0.065)]
    laid = rng.random((L, len(C))) < 0.7
    full = leg_floors(P, yaw, C, H, Y, held, 0.01, 1.0, laid)
    above = np.where(np.arange(L) % 2 == 0, np.maximum(P[:, 0, 2], P[:, -1, 2]), rng.uniform(0.3, 1.0, L))
    got = leg_floors(P, yaw, C, H, Y, held, 0.01, 1.0, laid, above=above)
    same = np.all(got == full, axis=1)
    cut = ~same
    assert np.isneginf(got[cut]).all() and np.all(full[cut].max(axis=1) <= above[cut])
    higher = full.max(axis=1) > above
    assert np.array_equal(same | ~higher, np.ones(L, bool))  # every leg under a higher floor is weighed
    assert cut.sum() >= 10 and (same & np.isfinite(full).any(axis=1)).sum() >= 10  # both kinds met


def test_the_separating_axes_from_sines_are_the_plain_ones():
    """motion.blend_clear._sat_cs (the yaws' sines and cosines taken once) gives _sat's answers,
    bit for bit, near the contact too."""
    from motion.blend_clear import _own_radii, _sat, _sat_cs

    rng = np.random.default_rng(5)
    K = 20000
    ya, yb = rng.uniform(-4, 4, K), rng.uniform(-4, 4, K)
    ya[:2000] = 0.0
    yb[1000:3000] = math.pi / 2
    h0, h1 = rng.uniform(0.02, 0.2, K), rng.uniform(0.02, 0.1, K)
    e0, e1 = rng.uniform(0.02, 0.2, K), rng.uniform(0.02, 0.1, K)
    r = rng.uniform(0.0, 0.5, K)
    t = rng.uniform(-math.pi, math.pi, K)
    dx, dy = r * np.cos(t), r * np.sin(t)
    dx[3000:5000] = (h0 + e0)[3000:5000]  # touching along x with both unturned
    ya[3000:5000] = yb[3000:5000] = 0.0
    dy[3000:5000] = 0.0
    want = _sat(dx, dy, ya, h0, h1, yb, e0, e1)
    ca, sa, cb, sb = np.cos(ya), np.sin(ya), np.cos(yb), np.sin(yb)
    got = _sat_cs(dx, dy, ca, sa, *_own_radii(ca, sa, h0, h1), h0, h1, cb, sb, *_own_radii(cb, sb, e0, e1), e0, e1)
    assert np.array_equal(got, want)
    assert 0.2 < want.mean() < 0.8


def test_clearing_times_are_clearing_time_leg_by_leg():
    rng = np.random.default_rng(3)
    C, H, Y = _wall(rng, 80)
    qa, qb = _legs(rng, 60)
    m = Masonry(C, H, Y, SIZE)
    plain, clear = clearing_times(ARM, qa, qb, lambda P, yaw, above: leg_floors(
        P, yaw, C, H, Y, np.tile(SIZE, (len(P), 1)), m.clearance, 1.0, above=above))
    risen = 0
    for l_ in range(len(qa)):
        want = clearing_time(ARM, qa[l_], qb[l_], m)
        assert (plain[l_], clear[l_]) == want
        risen += want[1] > want[0]
    assert risen >= 3  # some legs rise over the masonry (the rare path is compared too)


class _Sized(SimpleNamespace):
    def __len__(self):
        return len(self.x)


def test_the_schedules_run_masonry_gives_the_extras_of_the_plain_loop():
    from kbts.site_schedule import _LaidMasonry

    g = np.arange(-1.6, 1.6, 0.25)
    X, Yg, Z = np.meshgrid(g, g, [0.03, 0.1, 0.17, 0.24], indexing="ij")
    n = X.size
    bricks = _Sized(x=X.ravel(), y=Yg.ravel(), z=Z.ravel(), yaw=np.zeros(n), along=np.full(n, SIZE[0]),
                    across=np.full(n, SIZE[1]), height=np.full(n, SIZE[2]))
    rng = np.random.default_rng(7)
    order = rng.permutation(n).tolist()
    laid = _LaidMasonry(SimpleNamespace(bricks=bricks, lintels=[]), order)
    rows = order[-30:]
    base = np.array([0.1, -0.2, 0.0, 0.3])
    run = laid.of(rows, base, ARM.tool_reach)
    params = CycleParams()
    ends = np.c_[rng.uniform(-0.8, 1.0, (400, 2)), rng.uniform(-0.1, 0.15, 400), np.zeros(400)]
    T = ARM.brick_tool_pose_batch(ends)
    T = T[ARM.inverse_batch(T)[1]][:60]
    assert len(T) == 60
    pick_T, place_T = T[:30], T[30:]
    q0 = ARM.inverse(pick_T[0])
    batch = clearing_extras(ARM, pick_T, place_T, params, run, start_q=q0)
    grouped = clearing_extras(ARM, pick_T, place_T, params, lambda j: run(j), start_q=q0)
    plain = _plain_extras(pick_T, place_T, params, run, q0)
    assert set(batch) == set(plain) == set(grouped)
    for name in batch:
        assert np.array_equal(batch[name], plain[name], equal_nan=True)
        assert np.array_equal(grouped[name], plain[name], equal_nan=True)
    assert sum(float(np.nansum(v)) for v in batch.values()) > 0  # some legs rise: not all zeros
    assert (~np.isnan(batch["transfer"])).sum() >= 10


def _plain_extras(pick_T, place_T, params, masonry_of, start_q):
    """clearing_extras as it was before the batch (session 15): clearing_time leg by leg, from
    the same leg ends (:func:`motion.cycle_estimate.free_leg_ends`)."""
    from motion.cycle_estimate import FREE_LEGS, free_leg_ends

    q_pick, q_place, mortar, ok = free_leg_ends(ARM, pick_T, place_T, params)
    N = len(q_pick)
    out = {name: np.zeros(N) for name in FREE_LEGS}
    for i in range(N):
        if not ok[i]:
            for name in FREE_LEGS:
                out[name][i] = np.nan
            continue
        m = masonry_of(i)
        if m is None or len(m.centres) == 0:
            continue
        prev = q_place[i - 1] if i > 0 else start_q
        legs = {"return": (prev, q_pick[i]), "transfer": (q_pick[i], mortar[0]), "transfer_place": (mortar[1], q_place[i])}
        for name, (qa, qb) in legs.items():
            plain, clear = clearing_time(ARM, qa, qb, m, params.transfer_scales)
            out[name][i] = clear - plain
    return out


def test_the_scalar_rest_to_rest_time_is_the_vectorised_ones():
    from motion.cycle_estimate import _r2r
    from motion.profiles import rest_to_rest_duration

    rng = np.random.default_rng(4)
    D = np.r_[0.0, 1e-9, rng.uniform(0, 3, 300), rng.uniform(0, 1e-3, 100)]
    n = len(D)
    v, a, j = rng.uniform(0.1, 3, n), rng.uniform(0.2, 10, n), rng.uniform(1, 100, n)
    j[::7] = np.inf
    want = rest_to_rest_duration(D, v, a, j)
    got = np.array([_r2r(*x) for x in zip(D, v, a, j)])
    assert np.array_equal(got, want)
    # every branch is met: cruising at v, reaching a only, reaching neither
    aj = np.where(np.isinf(j), 0.0, a / np.where(np.isinf(j), 1.0, j))
    t1v = np.where(v >= a * aj, v / a + aj, 2.0 * np.sqrt(v / j))
    cruise = D >= v * t1v
    acc = ~cruise & (D >= 2.0 * a * aj * aj)
    assert cruise.any() and acc.any() and (~cruise & ~acc & (D > 0)).any()


def test_clearing_extras_kept_answers_are_the_computed_ones():
    """clearing_extras' memo (session 17): a repeated ask gets the computed numbers (a copy: the
    caller may change it), an ask differing in the masonry, the start or a pose gets its own."""
    from motion.cycle_estimate import _clearing_extras

    rng = np.random.default_rng(9)
    C, H, Y = _wall(rng, 70)
    params = CycleParams()
    ends = np.c_[rng.uniform(-0.8, 1.0, (300, 2)), rng.uniform(-0.1, 0.15, 300), np.zeros(300)]
    T = ARM.brick_tool_pose_batch(ends)
    T = T[ARM.inverse_batch(T)[1]][:16]
    pick_T, place_T = T[:8], T[8:]
    q0 = ARM.inverse(pick_T[0])
    m1 = Masonry(C, H, Y, SIZE)
    m2 = Masonry(C[:35], H[:35], Y[:35], SIZE)
    cases = [(pick_T, place_T, m1, q0), (pick_T, place_T, m2, q0), (pick_T, place_T, m1, None),
             (place_T, pick_T, m1, q0)]
    first = [clearing_extras(ARM, a, b, params, lambda j, m=m: m, start_q=q) for a, b, m, q in cases]
    for got in first:
        for v in got.values():
            v[:] = -7.0  # the caller's copy, not the memo's
    differ = 0
    for a, b, m, q in cases:
        again = clearing_extras(ARM, a, b, params, lambda j, m=m: m, start_q=q)
        want = _clearing_extras(ARM, a, b, params, lambda j, m=m: m, start_q=q)
        assert set(again) == set(want)
        for name in want:
            assert np.array_equal(again[name], want[name], equal_nan=True)
        differ += sum(float(np.nansum(v)) for v in want.values()) > 0
    assert differ >= 2  # some asks have extras (the numbers compared are not all zeros)
    a0 = _clearing_extras(ARM, pick_T, place_T, params, lambda j: m1, start_q=q0)
    a1 = _clearing_extras(ARM, pick_T, place_T, params, lambda j: m2, start_q=q0)
    assert any(not np.array_equal(a0[k], a1[k], equal_nan=True) for k in a0)  # the masonry matters


def test_the_batched_lift_profiles_are_the_plain_ones():
    """The phased clearing motion's times of several held heights at once (session 17:
    clear_lift.phased_times, the lift's profiles in one batch) are _phased_time's, height by
    height, and the batched profile positions rest_to_rest_position's, bit for bit, over every
    branch of the profile (cruise, acceleration-limited, jerk-limited only, no jerk limit)."""
    from motion.clear_lift import phased_times, profile_positions
    from motion.cycle_estimate import _phased_time
    from motion.profiles import rest_to_rest_position

    rng = np.random.default_rng(21)
    for v, a, j in ((0.3, 1.0, 10.0), (0.3, 1.0, np.inf), (2.0, 0.5, 3.0)):
        Ds = np.r_[0.0, 1e-7, 0.004, rng.uniform(0.0, 0.6, 9)]
        grids = np.stack([np.linspace(0.0, 1.3 * D / v + 0.5, 65) for D in Ds])
        got = profile_positions(Ds, v, a, j, grids)
        for k, D in enumerate(Ds):
            assert np.array_equal(got[k], rest_to_rest_position(float(D), v, a, j, grids[k]))
    risen = 0
    for _ in range(40):
        M = int(rng.integers(3, 24))
        qa, qb = rng.uniform(0.0, 0.2, 2)
        req = rng.uniform(-0.1, 0.4, M)
        t_swing = np.sort(rng.uniform(0.0, 1.5, M))
        T_swing = float(t_swing[-1]) + 0.1
        top = max(float(req.max()), qa, qb)
        holds = [top, top + 0.01, top + 0.03]
        want = [_phased_time(qa, qb, h, req, t_swing, T_swing, 0.4, 2.0, 20.0) for h in holds]
        assert phased_times(qa, qb, holds, req, t_swing, T_swing, 0.4, 2.0, 20.0) == want
        risen += want[0] > T_swing
    assert risen >= 5  # the lift sets the time in some (the waits and late descents are met)
