"""Arm benchmark (issue 3 section 6): closed-form IK vs numeric IK, profiles vs ruckig,
Cartesian path generation (RMRC vs IK), brick cycles for the house.

Run: ``.venv/bin/python benchmarks/bench_arm.py`` (about a minute on 2 cores).
"""
from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import numpy as np
from ruckig import InputParameter, Ruckig, Synchronization, Trajectory
from scipy.optimize import least_squares

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from motion.cartesian import linear_move  # noqa: E402
from motion.errors import UnreachableError  # noqa: E402
from motion.pickplace import CycleParams, brick_cycle, cycle_times  # noqa: E402
from motion.profiles import plan  # noqa: E402
from motion.robot import load_robot  # noqa: E402

RNG = np.random.default_rng(2026)
ROBOT = load_robot()
ARM = ROBOT.arm
LO, HI = ARM.joint_limits[:, 0], ARM.joint_limits[:, 1]


def line(label: str, value: str, anchor: str = "") -> None:
    print(f"  {label:<46} {value:>22}   {anchor}")


# ------------------------------------------------------------------------------ IK
def _skew(w: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def numeric_ik(T: np.ndarray, x0: np.ndarray) -> tuple[np.ndarray, int]:
    """Baseline: scipy least_squares (Levenberg-Marquardt) on the forward model, residual
    [p - p_d; vec(R - R_d)] (12,) with its exact Jacobian from Arm.jacobian (finite differences
    where the linkage is singular). A skew-part orientation residual would have false minima at
    half turns, and bounds (trf) cut the success rate to ~70 %: this is the kinder baseline."""
    Rd, pd = T[:3, :3], T[:3, 3]

    def res(q):
        F = ARM.forward(q)
        return np.concatenate([F[:3, 3] - pd, (F[:3, :3] - Rd).ravel()])

    def jac(q):
        try:
            J = ARM.jacobian(q)
        except UnreachableError:
            r0 = res(q)
            return np.stack([(res(q + e) - r0) / 1e-7 for e in np.eye(5) * 1e-7], 1)
        F = ARM.forward(q)
        out = np.empty((12, 5))
        out[:3] = J[:3]
        for i in range(5):
            out[3:, i] = (_skew(J[3:, i]) @ F[:3, :3]).ravel()
        return out

    r = least_squares(res, x0, jac=jac, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=100)
    return r.x, r.nfev


def bench_ik() -> None:
    print("closed-form IK vs numeric IK (scipy.optimize.least_squares)")
    n = 10_000
    Q = LO + (HI - LO) * RNG.random((n, 5))
    T = ARM.forward_batch(Q)
    Ts = list(T)
    for Ti in Ts[:200]:
        ARM.inverse(Ti)  # warm
    times = np.empty(n)
    pc = time.perf_counter_ns
    for i, Ti in enumerate(Ts):
        t0 = pc()
        ARM.inverse(Ti)
        times[i] = pc() - t0
    med, p99 = np.median(times) / 1e3, np.percentile(times, 99) / 1e3
    line("one call median / p99", f"{med:.2f} / {p99:.2f} us", "target <= 10 us")
    big = np.tile(T, (100, 1, 1))  # 1e6 poses
    t0 = time.perf_counter()
    qb, ok = ARM.inverse_batch(big)
    dt_b = time.perf_counter() - t0
    rate = len(big) / dt_b
    line("batch throughput (1e6 poses)", f"{rate / 1e6:.2f} M poses/s", "target >= 1 M/s")
    assert ok.all() and np.max(np.abs(qb[:n] - Q)) < 1e-9
    t0 = time.perf_counter()
    x0 = ARM.home
    succ = inlim = agree = nfev = 0
    for Ti, qi in zip(Ts, Q):
        qn, nf = numeric_ik(Ti, x0)
        nfev += nf
        F = ARM.forward(qn)
        if np.linalg.norm(F[:3, 3] - Ti[:3, 3]) < 1e-6 and np.allclose(F[:3, :3], Ti[:3, :3], atol=1e-6):
            succ += 1
            inlim += ARM.within_limits(qn)
            agree += bool(np.max(np.abs(qn - qi)) < 1e-6)
    dt_n = time.perf_counter() - t0
    per_n = dt_n / n * 1e6
    line("numeric IK per pose (from home)", f"{per_n:.0f} us", f"{nfev / n:.1f} evaluations/pose")
    line("numeric: pose reached / in joint range", f"{100 * succ / n:.1f} % / {100 * inlim / n:.1f} %",
         "closed form: 100 % / 100 %")
    line("numeric: same solution as closed form", f"{100 * agree / n:.1f} %", "(branch agreement)")
    line("ratio numeric / closed-form (one call)", f"{per_n / med:.0f} x", "target >= 100 x")
    line("ratio numeric / closed-form (batch)", f"{per_n / (1e6 / rate):.0f} x", "")


# ------------------------------------------------------------------------------ profiles
def ruckig_direct(q0, q1, dt: float) -> tuple[float, int]:
    inp = InputParameter(5)
    inp.current_position, inp.target_position = list(q0), list(q1)
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = list(ARM.v_max), list(ARM.a_max), list(ARM.j_max)
    inp.synchronization = Synchronization.Time
    traj = Trajectory(5)
    Ruckig(5).calculate(inp, traj)
    n = int(math.floor(traj.duration / dt)) + 1
    out = np.empty((n + 1, 5))
    for k in range(n):
        out[k] = traj.at_time(k * dt)[0]
    out[n] = traj.at_time(traj.duration)[0]
    return traj.duration, n + 1


def bench_profiles() -> None:
    print("S-curve PTP profiles (5 axes, sampled at 1 kHz) vs ruckig directly (at_time loop)")
    m = 300
    moves = [(LO + (HI - LO) * RNG.random(5), LO + (HI - LO) * RNG.random(5)) for _ in range(m)]
    dt = ROBOT.control.servo_period
    t0 = time.perf_counter()
    ref = [ruckig_direct(a, b, dt) for a, b in moves]
    t_ref = time.perf_counter() - t0
    res = {}
    for sync in ("time", "phase"):
        t0 = time.perf_counter()
        durs = [plan(a, b, ARM.v_max, ARM.a_max, ARM.j_max, kind="scurve", sync=sync).sample(dt).duration for a, b in moves]
        res[sync] = (time.perf_counter() - t0, np.array(durs))
    d_ref = np.array([r[0] for r in ref])
    samples = sum(r[1] for r in ref)
    line("ruckig direct: per move", f"{t_ref / m * 1e3:.2f} ms", f"{samples / m:.0f} samples/move")
    for sync, (t, d) in res.items():
        line(f"ours sync={sync}: per move", f"{t / m * 1e3:.2f} ms",
             f"time ratio ruckig/ours {t_ref / t:.1f} x; duration ratio ours/ruckig {np.mean(d / d_ref):.3f}")


# ------------------------------------------------------------------------------ Cartesian
def bench_cartesian() -> None:
    print("Cartesian linear paths (vertical gripper), per metre of path")
    lines = []
    while len(lines) < 12:
        r, phi, z, yaw = RNG.uniform(1.0, 2.0), RNG.uniform(-2, 2), RNG.uniform(-0.4, 2.0), RNG.uniform(-1, 1)
        T0 = ARM.brick_tool_pose(r * math.cos(phi), r * math.sin(phi), z, yaw)
        x, y = r * math.cos(phi) + RNG.uniform(-0.4, 0.4), r * math.sin(phi) + RNG.uniform(-0.4, 0.4)
        T1 = ARM.brick_tool_pose(x, y, z + RNG.uniform(-0.3, 0.3), yaw + RNG.uniform(-0.3, 0.3))
        try:
            linear_move(ARM, T0, T1)
        except UnreachableError:
            continue
        lines.append((T0, T1))
    length = sum(np.linalg.norm(b[:3, 3] - a[:3, 3]) for a, b in lines)
    from motion.cartesian import path_deviation
    out = {}
    for method in ("ik", "rmrc"):
        t0 = time.perf_counter()
        mvs = [linear_move(ARM, a, b, method=method) for a, b in lines]
        dt = time.perf_counter() - t0
        dev = max(path_deviation(ARM, mv.trajectory, mv.support)["line"] for mv in mvs)
        out[method] = dt / length
        line(f"{method}: generation per metre", f"{dt / length * 1e3:.1f} ms/m",
             f"max FK deviation {dev * 1e3:.5f} mm (bound 0.05 mm)")
    line("ratio RMRC / IK", f"{out['rmrc'] / out['ik']:.1f} x", "")


# ------------------------------------------------------------------------------ brick cycles
def house_bricks() -> tuple[np.ndarray, np.ndarray, str]:
    """Bricks (N, 4) [x, y, z, yaw] with their wall index (N,), from kbts.layout if it lays out
    data/walls/house.json, else generated along the walls (stretcher bond, openings skipped)."""
    doc = json.loads((ROOT / "data" / "walls" / "house.json").read_text())
    try:
        from kbts.catalog import Catalog
        from kbts.layout import layout_plan
        from kbts.spec import parse_plan

        lay = layout_plan(parse_plan(doc), Catalog.from_seed())
        b = lay.bricks
        walls = {w: i for i, w in enumerate(dict.fromkeys(b.wall.tolist()))}
        return (np.stack([b.x, b.y, b.z, b.yaw], 1), np.array([walls[w] for w in b.wall]),
                "kbts.layout of data/walls/house.json")
    except Exception as exc:  # layout not available / failing: generate along the walls
        why = f"{type(exc).__name__}"
    s = 1e-3 if doc.get("units") == "mm" else 1.0
    L, H, J = 0.215, 0.065, 0.010
    rows, wid = [], []
    for wi, w in enumerate(doc["walls"]):
        p0, p1 = np.array(w["start"], float) * s, np.array(w["end"], float) * s
        length = float(np.linalg.norm(p1 - p0))
        u = (p1 - p0) / length
        yaw = math.atan2(u[1], u[0])
        ops = [(o["offset"] * s, (o["offset"] + o["width"]) * s, o["sill"] * s, o["head"] * s) for o in w.get("openings", [])]
        for k in range(int(w["height"] * s // (H + J))):
            z = w.get("base_z", 0) * s + k * (H + J) + H / 2
            a = 0.0 if k % 2 == 0 else -(L + J) / 2
            while a + L <= length:
                c = a + L / 2
                if a >= 0 and not any(o0 - L / 2 < c < o1 + L / 2 and o2 <= z <= o3 for o0, o1, o2, o3 in ops):
                    rows.append((*(p0 + c * u), z, yaw))
                    wid.append(wi)
                a += L + J
    return np.array(rows), np.array(wid), f"generated along the house walls (layout unavailable: {why})"


def bench_cycles() -> None:
    print("brick cycles for the house (fixed arm base per wall stretch)")
    bricks, wall, source = house_bricks()
    n = len(bricks)
    deck = ROBOT.platform.height
    stretch = 2.4  # [m] wall length served from one arm base pose
    standoff = 1.3  # [m] arm base from the wall's centre line
    # pallet beside the robot (arm frame): bricks in layers on a floor pallet
    px = -0.4 + 0.225 * (np.arange(n) % 4)
    py = -1.1 - 0.11 * ((np.arange(n) // 4) % 3)
    pz = -deck + 0.15 + 0.065 * (7.5 - (np.arange(n) // 12) % 8)
    pick = np.stack([px, py, pz, np.zeros(n)], 1)
    place = np.empty((n, 4))
    for wi in np.unique(wall):
        sel = np.flatnonzero(wall == wi)
        b = bricks[sel]
        yaw = float(np.median(b[:, 3]))
        u = np.array([math.cos(yaw), math.sin(yaw)])
        nrm = np.array([-u[1], u[0]])
        o = b[:, :2] @ u
        o0 = o.min()
        st_idx = np.floor((o - o0) / stretch).astype(int)
        for s_i in np.unique(st_idx):
            m = st_idx == s_i
            centre_along = o0 + (s_i + 0.5) * stretch
            line0 = b[m][0, :2] - (b[m][0, :2] @ u) * u  # a point on the wall line
            base = line0 + centre_along * u + standoff * nrm
            yaw_a = math.atan2(-nrm[1], -nrm[0])  # arm x toward the wall
            c, s_ = math.cos(yaw_a), math.sin(yaw_a)
            d = b[m][:, :2] - base
            place[sel[m], 0] = c * d[:, 0] + s_ * d[:, 1]
            place[sel[m], 1] = -s_ * d[:, 0] + c * d[:, 1]
            place[sel[m], 2] = b[m][:, 2] - deck
            place[sel[m], 3] = b[m][:, 3] - yaw_a
    pick_T = ARM.brick_tool_pose_batch(pick)
    place_T = ARM.brick_tool_pose_batch(place)
    params = CycleParams()
    t0 = time.perf_counter()
    ct = cycle_times(ARM, pick_T, place_T, params, start_q=ARM.home, chain=True)
    dt = time.perf_counter() - t0
    line("bricks", f"{n}", source)
    line("reachable from their stretch's base", f"{int(ct.ok.sum())} ({100 * ct.ok.mean():.1f} %)",
         f"unreachable reasons: {sorted(set(r for r in ct.reason if r))}")
    line("batch cycle times: total compute", f"{dt * 1e3:.1f} ms", f"{dt / n * 1e4:.3f} s per 10,000 bricks (target < 2 s)")
    line("mean cycle time", f"{ct.mean:.2f} s", f"{3600 / ct.mean:.0f} bricks/h")
    order = sorted(((name, float(np.nanmean(v))) for name, v in ct.phases.items()), key=lambda x: -x[1])
    print("    mean phase durations [s]: " + ", ".join(f"{k} {v:.2f}" for k, v in order))
    # full sampled trajectories for a sample of bricks: cost, and agreement with the batch times
    idx = np.flatnonzero(ct.ok)[:: max(1, int(ct.ok.sum()) // 20)][:20]
    t0 = time.perf_counter()
    diffs = []
    for i in idx:  # without start_q: the cycle starts above the pick (no return phase)
        c = brick_cycle(ARM, pick_T[i], place_T[i], params)
        diffs.append(abs(c.duration - (ct.duration[i] - ct.phases["return"][i])))
    dt_full = (time.perf_counter() - t0) / len(idx)
    line("sampled brick_cycle (1 kHz) per brick", f"{dt_full * 1e3:.1f} ms",
         f"max |batch - sampled| duration {max(diffs):.2e} s over {len(diffs)} bricks")
    bench_blend(pick_T, place_T, idx)


def bench_blend(pick_T, place_T, idx) -> None:
    """Stopping at every phase (ptp transfers) against the blended cycle, with the technology
    rules' parameters for a standard brick in M4, chained over a sample of the house's bricks;
    the time-optimal bound of each cycle's own path beside it."""
    from dataclasses import replace

    from kbts.catalog import Catalog
    from kbts.catalog.rules import resolve_rules
    from kbts.program import cycle_params
    from motion.cycle_bound import cycle_bound

    rules = cycle_params(resolve_rules(Catalog.from_seed(), "uk-215x102.5x65", "m4"))
    print(f"  blended cycles: {len(idx)} chained bricks of the house, the rules' parameters (uk brick, m4)")
    for label, p, chain in (("before: ptp transfers, stop at every phase", replace(rules, transfer_method="ptp"), False),
                            ("blended (the rules), stopping at each retract's top", rules, False),
                            ("after: blended, each retract blended into the next return", rules, True)):
        q_prev, after, dur, bound, phases, t_plan = ARM.home, None, [], [], {}, 0.0
        for i in idx:
            t0 = time.perf_counter()
            # chained: a cycle runs from the previous release (its retract first) to its own
            c = brick_cycle(ARM, pick_T[i], place_T[i], p, start_q=q_prev, after=after, retract=not chain)
            t_plan += time.perf_counter() - t0
            q_prev = c.q[-1]
            after = c.poses["place"] if chain else None
            dur.append(c.duration)
            bound.append(cycle_bound(ARM, c, p))
            for k, v in c.breakdown().items():
                phases.setdefault(k, []).append(v)
        d, b = np.array(dur), np.array(bound)
        line(f"{label}: cycle mean / p95", f"{d.mean():.2f} / {np.percentile(d, 95):.2f} s",
             f"{3600 / d.mean():.0f} bricks/h (target >= 300)")
        line("    time-optimal bound mean, cycle / bound", f"{b.mean():.2f} s, {d.mean() / b.mean():.3f}",
             f"(target <= 1.15); planning {t_plan / len(idx) * 1e3:.0f} ms per brick")
        print("    phases [s]: " + ", ".join(f"{k} {np.mean(v):.2f}" for k, v in phases.items()))


def main() -> int:
    t0 = time.perf_counter()
    bench_ik()
    bench_profiles()
    bench_cartesian()
    bench_cycles()
    print(f"  total {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
