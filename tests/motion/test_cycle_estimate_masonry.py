"""The cycle estimate with the masonry (issue 18): a free leg over a wall higher than both its
ends takes longer than its plain rest-to-rest time, about as much longer as the clearing motion
(:mod:`motion.blend_phase`) takes over the plain blend; a leg with nothing under it, or only
masonry lower than its higher end, keeps its time; the schedule's laid masonry
(:class:`kbts.site_schedule._LaidMasonry`) is the bricks laid before and the lintels set
after their last support."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from motion.blend import State, segment
from motion.blend_clear import Masonry, clear_segment
from motion.cycle_estimate import add_extras, clearing_time
from motion.robot import load_robot

ARM = load_robot().arm
DT = 0.001
SIZE = (0.215, 0.1025, 0.065)


def _leg(frac: float, top: float, a=(0.9, -0.6, 0.05), b=(0.2, 1.0, 0.05)):
    qa = ARM.inverse(ARM.brick_tool_pose(*a, 0.0))
    qb = ARM.inverse(ARM.brick_tool_pose(*b, 0.0))
    a0, a1 = math.atan2(a[1], a[0]), math.atan2(b[1], b[0])
    aw = a0 + frac * (a1 - a0)
    C = np.array([[r * math.cos(aw), r * math.sin(aw), top - 0.5 * SIZE[2]] for r in np.arange(0.3, 1.3, 0.225)])
    return qa, qb, Masonry(C, np.tile(0.5 * np.array(SIZE), (len(C), 1)), np.full(len(C), aw), SIZE)


@pytest.mark.parametrize("frac", [0.15, 0.85])
def test_a_leg_over_a_wall_is_estimated_about_as_much_longer_as_its_clearing_motion(frac):
    qa, qb, wall = _leg(frac, 0.35)
    plain_t, clear_t = clearing_time(ARM, qa, qb, wall)
    a, b = State.rest(qa), State.rest(qb)
    plain = segment(a, b, ARM.v_max, ARM.a_max, ARM.j_max, dt=DT)
    built = clear_segment(ARM, a, b, ARM.v_max, ARM.a_max, ARM.j_max, dt=DT, masonry=wall)
    actual = built.duration - plain.duration
    assert actual > 0.2  # the case needs the lift over the wall
    assert abs(plain_t - plain.duration) < 0.05  # the rest-to-rest estimate of the plain leg
    assert 0.5 * actual <= clear_t - plain_t <= 1.5 * actual


@pytest.mark.parametrize("frac, top, a, b", [
    (0.3, 0.5, (0.9, -0.6, 0.05), (0.2, 1.0, 0.05)),  # the wall a third of the way, level ends
    (0.7, 0.65, (0.9, -0.6, 0.05), (0.2, 1.0, 0.05)),  # a higher wall near the end
    (0.3, 0.5, (0.9, -0.6, -0.3), (0.2, 1.0, 0.2)),  # from a low pick up to a higher end
    (0.5, 0.5, (1.2, 0.0, -0.4), (0.0, 1.0, 0.3)),  # the garden's transfer from a pallet across
])
def test_a_rise_over_a_top_course_is_estimated_as_the_phased_motion_takes_it(frac, top, a, b):
    # issue 18, session 15: the estimate times the lift as motion.blend_phase moves it (up at
    # once, the swing waiting only until the rising lift is above each floor, down as late as the
    # floors ahead allow); session 13's (the swing waiting for the lift to be all the way up, the
    # descent after the last floor) was 0.21-0.32 s longer here than the built motion
    qa, qb, wall = _leg(frac, top, a, b)
    plain_t, clear_t = clearing_time(ARM, qa, qb, wall)
    A, B = State.rest(qa), State.rest(qb)
    plain = segment(A, B, ARM.v_max, ARM.a_max, ARM.j_max, dt=DT)
    built = clear_segment(ARM, A, B, ARM.v_max, ARM.a_max, ARM.j_max, dt=DT, masonry=wall)
    assert built.duration - plain.duration > 0.1  # the lift rises over it
    assert clear_t - plain_t == pytest.approx(built.duration - plain.duration, abs=0.1)


@pytest.mark.parametrize("D, v, a, j", [(0.3, 0.5, 1.0, 5.0), (0.01, 0.5, 1.0, 5.0), (0.1, 0.5, 1.0, 5.0),
                                        (2.0, 1.0, 2.0, 50.0), (0.5, 0.3, 2.0, math.inf)])
def test_the_profile_position_is_the_time_optimal_rest_to_rest_move(D, v, a, j):
    from motion.cycle_estimate import _reach_times
    from motion.profiles import rest_to_rest_position

    tr = segment(State.rest(np.array([0.0])), State.rest(np.array([D])), np.array([v]), np.array([a]),
                 np.array([j if math.isfinite(j) else 1e7]), dt=DT)
    assert np.abs(rest_to_rest_position(D, v, a, j, tr.t) - tr.q[:, 0]).max() < 1e-5
    k = len(tr.t) // 3
    assert _reach_times(D, v, a, j, np.array([tr.q[k, 0] / D]))[0] == pytest.approx(tr.t[k], abs=0.01)


def test_a_leg_with_nothing_higher_than_its_ends_keeps_its_time():
    qa, qb, wall = _leg(0.5, 0.35)
    low = Masonry(wall.centres - [0.0, 0.0, 0.5], wall.half, wall.yaw, SIZE)
    for m in (None, low):
        plain_t, clear_t = clearing_time(ARM, qa, qb, m)
        assert clear_t == pytest.approx(plain_t)


def test_extras_lengthen_the_free_legs_by_their_blend_ratio():
    from motion.pickplace import CycleTimes

    ct = CycleTimes(np.array([10.0, 12.0]), {"return": np.array([2.0, 2.0]), "transfer": np.array([3.0, 3.0])},
                    np.array([True, True]), [None, None])
    out = add_extras(ct, {"return": np.array([0.0, 1.0]), "transfer": np.array([0.5, np.nan])}, {"transfer": 0.5})
    assert out.duration.tolist() == pytest.approx([10.25, 13.0])
    assert out.phases["transfer"].tolist() == pytest.approx([3.25, 3.0])


def test_the_schedule_masonry_is_what_was_laid_before_with_lintels_after_their_supports():
    from kbts.site_schedule import _LaidMasonry

    n = 4
    bricks = SimpleNamespace(x=np.arange(n) * 0.225, y=np.zeros(n), z=np.full(n, 0.03), yaw=np.zeros(n),
                             along=np.full(n, SIZE[0]), across=np.full(n, SIZE[1]), height=np.full(n, SIZE[2]))
    layout = SimpleNamespace(bricks=_Sized(bricks, n),
                             lintels=[SimpleNamespace(x=0.3, y=0.0, z=0.2, yaw=0.0, length=1.0, width=0.1,
                                                      height=0.15, supports=(0, 2))])
    laid = _LaidMasonry(layout, [2, 0, 1, 3])  # the laying order
    of = laid.of([2, 0, 1, 3], np.array([0.0, -1.0, 0.0, 0.0]))
    assert of(0) is None  # the first brick laid
    assert len(of(1).centres) == 1  # brick 2 under brick 0's cycle
    m = of(2)  # brick 1: bricks 2 and 0 laid, the lintel on them set
    assert len(m.centres) == 3 and np.isclose(m.half[:, 0].max(), 0.5)
    assert np.allclose(m.centres[-1], (0.3, 1.0, 0.2))  # in the arm base frame at (0, -1)


class _Sized(SimpleNamespace):
    def __init__(self, ns, n):
        super().__init__(**vars(ns))
        self._n = n

    def __len__(self):
        return self._n


def test_the_tool_never_leaves_the_arms_tool_reach():
    lo, hi = ARM.joint_limits.T
    q = lo + np.random.default_rng(3).random((20000, 5)) * (hi - lo)
    T = ARM.forward_batch(np.r_[q, [lo, hi]])
    assert np.hypot(T[:, 0, 3], T[:, 1, 3]).max() <= ARM.tool_reach
    assert np.hypot(T[:, 0, 3], T[:, 1, 3]).max() > 0.9 * ARM.tool_reach  # a bound, not a guess far off


def test_the_laid_masonry_out_of_the_tools_reach_is_left_out_with_the_same_floors():
    """A site of walls far wider than the arm's reach (a 16 m x 16 m grid of three courses): the
    masonry a cycle keeps above holds only the boxes the tool can be near, and every leg's
    estimate is the one over the whole site's masonry."""
    from kbts.site_schedule import _LaidMasonry

    g = np.arange(-8.0, 8.0, 0.25)
    X, Y, Z = np.meshgrid(g, g, [0.03, 0.1, 0.17], indexing="ij")
    n = X.size
    bricks = SimpleNamespace(x=X.ravel(), y=Y.ravel(), z=Z.ravel(), yaw=np.zeros(n), along=np.full(n, SIZE[0]),
                             across=np.full(n, SIZE[1]), height=np.full(n, SIZE[2]))
    layout = SimpleNamespace(bricks=_Sized(bricks, n), lintels=[])
    rng = np.random.default_rng(5)
    order = rng.permutation(n).tolist()
    laid = _LaidMasonry(layout, order)
    rows = order[-6:]  # the last bricks laid: everything else is under them
    base = np.array([0.4, -0.3, 0.0, 0.7])
    near, whole = laid.of(rows, base, ARM.tool_reach), laid.of(rows, base)
    ends = [(0.9, -0.6, 0.1), (0.2, 1.0, 0.1), (-1.1, 0.4, 0.12), (2.0, 0.8, 0.1)]
    Q = [ARM.inverse(ARM.brick_tool_pose(*p, 0.0)) for p in ends]
    over = 0
    for j in range(len(rows)):
        assert len(near(j).centres) < 0.2 * len(whole(j).centres)
        for a in range(len(Q)):
            qa, qb = Q[a], Q[(a + 1 + j) % len(Q)]
            t_near, t_whole = clearing_time(ARM, qa, qb, near(j)), clearing_time(ARM, qa, qb, whole(j))
            assert t_near == pytest.approx(t_whole, abs=1e-12)
            over += t_whole[1] > t_whole[0]
    assert over > 0  # some legs rise over the masonry: the floors compared are not all empty
    # and the floor itself, anywhere the tool can be (points out to the reach's rim)
    r = ARM.tool_reach * np.sqrt(rng.random(4000))
    a = rng.uniform(-math.pi, math.pi, 4000)
    P = np.c_[r * np.cos(a), r * np.sin(a), rng.uniform(0.0, 0.3, 4000)]
    yaw = rng.uniform(-math.pi, math.pi, 4000)
    for j in range(len(rows)):
        f_near, f_whole = near(j).floor(P, yaw, 1.0), whole(j).floor(P, yaw, 1.0)
        assert np.isfinite(f_whole).sum() > 1000 and np.array_equal(f_near, f_whole)
