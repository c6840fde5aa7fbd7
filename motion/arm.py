r"""Kinematics of the 5-d.o.f. closed-chain (pantograph) cylindrical arm.

Joint vector ``q = [theta1, d2, d3, theta4, theta5]`` [rad, m, m, rad, rad].

Geometry (the paper's Fig. 2, section 3.1; its scanned equations are garbled, so this model is
derived afresh from the description and kept self-consistent: :meth:`Arm.inverse` is the exact
inverse of :meth:`Arm.forward`)::

        side view, in the arm's vertical plane (radial axis u to the right, z up)

                          E
                         /\
                  L     /  \   l
                       /    \
                      /      F  .
                     D        \   .   L (FG)
               l    / \    L   \    .
                   /   \ (CF)   \     G ===(theta4 pitch)=== H ---- g ---- P  (tool point)
                  /     \        \                 d        roll axis n (theta5)
    pivot O  ----+       C - - - -+    C = O + (d3, d2): driven by the linear axes
    (o_r, o_z)   |  l   (input)
                 |
        theta1 --+-- column axis (z of the arm base frame), arm base frame origin on the deck

    parallelogram CDEF: |DC| = |EF| = l, |DE| = |CF| = L;  O, D, E collinear (|OD| = l,
    |OE| = l + L); E, F, G collinear (|EG| = l + L); so triangle O-E-G is triangle O-D-C
    scaled by k = (L + l) / l and  G - O = k (C - O)  (the pantograph's amplification).

Constants (all from ``data/robots/construction-robot.yaml``, section ``arm``):

- ``l`` [m]: the short links CD = EF (and OD).
- ``L`` [m]: the long links DE = CF (and FG); ``k = (L + l) / l`` [-].
- ``pivot_r``, ``pivot_z`` [m]: the fixed pivot O, radial distance from the theta1 axis and
  height above the arm base frame origin.
- ``wrist_d`` [m]: G -> H, the pitch axis (at G, axis w) to the roll flange H along n.
- ``tool_offset = (g, t_s, t_a)`` [m]: H -> P in the tool frame (g along the roll axis n;
  t_s, t_a lateral offsets, zero for the brick gripper: P is the centre of the grasp, i.e. of
  the held brick).

Linkage angles (C - O = (d3, d2), c = |C - O|):
``alpha1 = acos(c / 2l)`` (half the opening angle at D, between OD and OC),
``alpha2 = atan2(d2, d3)`` (elevation of OC; the paper's arccos loses the sign of d2).
Link OD points at ``alpha2 + alpha1``, links DC and EG at ``alpha2 - alpha1``. The pitch motor
sits on link EG, so the roll axis makes the angle
``beta = 90deg - alpha1 + alpha2 + theta4`` with the vertical (the paper's beta): the
parallelogram couples the wrist's orientation to the linkage.

Frames. Arm base frame {0}: origin on the theta1 axis at the arm base on the platform deck,
z up. ``u = (c1, s1, 0)`` radial, ``w = (-s1, c1, 0)`` tangential (the pitch axis),
``n = sin(beta) u + cos(beta) z`` (roll axis, tool x), ``m = cos(beta) u - sin(beta) z``.
Tool frame (the paper's R_5^0 columns n, s, a)::

    n = sin(b) u + cos(b) z
    s = -c5 w + s5 m
    a =  s5 w + c5 m                          (n x s = a)
    G = (o_r + k d3) u + (o_z + k d2) z
    P = G + d n + R (g, t_s, t_a)

These are exactly the columns of the paper's R_5^0 (n = [s1 sin b, -c1 sin b, cos b], ...)
with its radial direction (s1, -c1, 0), i.e. its theta1 measured from -y; here theta1 is
measured from +x (u = (c1, s1, 0)), the usual convention. The paper's position formulas mix
(s1, c1) and (s1, -c1) (scanning damage); the model above is the consistent version.

Gripper vertical (brick placement) is ``beta = 180deg``: ``n = -z``. The held brick's frame
(x along its length, z up, origin at its centre = P) is ``[-a, -s, -n]``, so
:meth:`Arm.brick_tool_pose` gives ``R = Rz(yaw) M`` with ``M = [[0,0,-1],[0,-1,0],[-1,0,0]]``
(M = M^T = M^-1) and then ``theta5 = theta1 - yaw``: a brick lying radially needs no roll.

Inverse (closed form, every branch explicit): G from P and R; ``theta1 = atan2(G_y, G_x)``
(the radius o_r + k d3 is positive over the joint range, so one branch); d2, d3 from G;
beta = atan2(n.u, n.z); theta4 from beta, alpha1, alpha2 (wrapped into its range, which is
narrower than 360deg, so unique); ``theta5 = atan2(a.w, -s.w)``. Unlike the paper's formulas,
nothing divides by sin(beta), so the vertical gripper (sin(beta) = 0) is a regular pose. A
5-axis arm cannot reach every orientation: a target whose roll axis n leaves the arm's
vertical plane (|n.w| > ``ORIENTATION_TOL``) raises ``UnreachableError(reason="outside_reach")``.

Singularities: the linkage stretched (c -> 2l, d alpha1/dc -> inf) or folded (c -> 0), and G
on the theta1 axis (o_r + k d3 -> 0); the YAML joint ranges keep clear of all three.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from motion.errors import MotionError, UnreachableError

ORIENTATION_TOL = 1e-6  # [-] |n . w| above this: the orientation is not reachable by 5 axes
LIMIT_TOL = 1e-9  # [rad or m] joint-limit slack accepted by inverse()
BATCH_CHUNK = 8192  # rows per inverse_batch chunk
SINGULAR_MARGIN = 1e-3  # [m] c within this of 0 or 2l, or G radius below it: singular

JOINT_NAMES = ("theta1", "d2", "d3", "theta4", "theta5")
TWO_PI = 2.0 * math.pi


@dataclass(frozen=True, eq=False)
class Arm:
    """The arm's geometry and axis limits (built by :func:`motion.robot.load_robot`).

    Arrays are (5,) per joint in joint units (rad or m): ``joint_limits`` (5, 2) [min, max],
    ``v_max`` [/s], ``a_max`` [/s^2], ``j_max`` [/s^3], ``resolution`` [per encoder count].
    """

    l: float  # [m] short link
    L: float  # [m] long link
    pivot_r: float  # [m] pivot O radial offset from the theta1 axis
    pivot_z: float  # [m] pivot O height above the base frame origin
    wrist_d: float  # [m] G -> H along the roll axis
    tool_offset: tuple[float, float, float]  # [m] (g, t_s, t_a): H -> P in the tool frame
    joint_limits: np.ndarray  # (5, 2) [rad | m]
    v_max: np.ndarray  # (5,)
    a_max: np.ndarray  # (5,)
    j_max: np.ndarray  # (5,)
    resolution: np.ndarray  # (5,) [rad | m] per encoder count
    names: tuple[str, ...] = JOINT_NAMES
    home: np.ndarray | None = None  # (5,) home configuration
    links: tuple = field(default_factory=tuple)  # tuple[motion.robot.LinkSpec, ...]

    def __post_init__(self) -> None:
        jl = np.asarray(self.joint_limits, dtype=float).reshape(5, 2)
        object.__setattr__(self, "joint_limits", jl)
        for name in ("v_max", "a_max", "j_max", "resolution"):
            object.__setattr__(self, name, np.asarray(getattr(self, name), dtype=float).reshape(5))
        if self.home is not None:
            object.__setattr__(self, "home", np.asarray(self.home, dtype=float).reshape(5))
        object.__setattr__(self, "tool_offset", tuple(float(v) for v in self.tool_offset))
        # plain-float caches for the scalar hot paths
        object.__setattr__(self, "_lim", tuple(tuple(map(float, r)) for r in jl))
        object.__setattr__(self, "_lo", jl[:, 0] - LIMIT_TOL)
        object.__setattr__(self, "_hi", jl[:, 1] + LIMIT_TOL)

    def with_margin(self, margin) -> "Arm":
        """This arm with every joint range shrunk by ``margin`` (5,) [rad | m] at both ends (what
        the site planner checks reach with, so a stop a little off its pose still reaches)."""
        m = np.broadcast_to(np.asarray(margin, dtype=float), (5,))
        if np.any(m < 0) or not np.all(np.isfinite(m)):
            raise MotionError(f"joint margins must be finite and >= 0, got {m.tolist()}", code="invalid_argument")
        jl = self.joint_limits + np.c_[m, -m]
        if np.any(jl[:, 1] <= jl[:, 0]):
            bad = [self.names[i] for i in np.flatnonzero(jl[:, 1] <= jl[:, 0])]
            raise MotionError(f"joint margins leave no range for {bad}", code="invalid_argument")
        return dataclasses.replace(self, joint_limits=jl)

    # ------------------------------------------------------------------ constants
    @property
    def k(self) -> float:
        """Pantograph amplification k = (L + l) / l [-]."""
        return (self.L + self.l) / self.l

    @property
    def tool_reach(self) -> float:
        """[m] an upper bound of the tool point's horizontal distance from the arm base's vertical
        axis over the joint ranges (:meth:`forward`: the radius pivot_r + k d3 plus the tool's
        offsets along unit axes; what may lie out of the tool's way, whatever the joints)."""
        d3 = float(np.abs(self.joint_limits[2]).max()) + LIMIT_TOL
        e = abs(self.wrist_d + self.tool_offset[0])
        return abs(self.pivot_r) + self.k * d3 + e + abs(self.tool_offset[1]) + abs(self.tool_offset[2])

    @property
    def g(self) -> float:
        """Tool length g [m]: H -> P along the roll axis."""
        return self.tool_offset[0]

    # ------------------------------------------------------------------ linkage
    def linkage_angles(self, d2: float, d3: float) -> tuple[float, float]:
        """(alpha1, alpha2) [rad] of the linkage for C - O = (d3, d2) [m]."""
        c = math.hypot(d2, d3)
        return math.acos(c / (2.0 * self.l)), math.atan2(d2, d3)

    def linkage_points(self, q) -> dict[str, np.ndarray]:
        """The points O, C, D, E, F, G, H, P in the arm base frame [m] for joints q (5,) (for
        drawing/sim): :meth:`linkage_points_batch` of the one configuration (no caller needs it
        in a loop; the collision check's probes take the batch)."""
        return {k: v[0] for k, v in self.linkage_points_batch(np.array([_joints(q)])).items()}

    def linkage_points_batch(self, q: np.ndarray) -> dict[str, np.ndarray]:
        """Vectorised :meth:`linkage_points`: q (N, 5) -> {point: (N, 3)} in the arm base frame [m]."""
        q = np.asarray(q, dtype=float).reshape(-1, 5)
        t1, d2, d3 = q[:, 0], q[:, 1], q[:, 2]
        a1, a2 = np.arccos(np.hypot(d2, d3) / (2.0 * self.l)), np.arctan2(d2, d3)
        u = np.stack([np.cos(t1), np.sin(t1), np.zeros_like(t1)], axis=1)
        z = np.array([0.0, 0.0, 1.0])
        O = self.pivot_r * u + self.pivot_z * z

        def plane(r, ang):
            return r * (np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * z)

        D = O + plane(self.l, a2 + a1)
        C = D + plane(self.l, a2 - a1)
        E = O + plane(self.l + self.L, a2 + a1)
        F = E + plane(self.l, a2 - a1)
        G = E + plane(self.l + self.L, a2 - a1)
        T = self.forward_batch(q)
        H = G + self.wrist_d * T[:, :3, 0]
        return {"O": O, "C": C, "D": D, "E": E, "F": F, "G": G, "H": H, "P": T[:, :3, 3].copy()}

    # ------------------------------------------------------------------ forward
    def forward(self, q) -> np.ndarray:
        """Tool pose T (4, 4) in the arm base frame for joints q (5,) [rad, m, m, rad, rad]."""
        t1, d2, d3, t4, t5 = _joints(q)
        c = math.hypot(d2, d3)
        a1 = math.acos(min(c / (2.0 * self.l), 1.0))
        beta = 0.5 * math.pi - a1 + math.atan2(d2, d3) + t4
        c1, s1 = math.cos(t1), math.sin(t1)
        cb, sb = math.cos(beta), math.sin(beta)
        c5, s5 = math.cos(t5), math.sin(t5)
        k = self.k
        # n = sb u + cb z ; m = cb u - sb z ; s = -c5 w + s5 m ; a = s5 w + c5 m
        nx, ny, nz = sb * c1, sb * s1, cb
        mx, my, mz = cb * c1, cb * s1, -sb
        sx, sy, sz = c5 * s1 + s5 * mx, -c5 * c1 + s5 * my, s5 * mz
        ax, ay, az = -s5 * s1 + c5 * mx, s5 * c1 + c5 * my, c5 * mz
        r = self.pivot_r + k * d3
        g, ts, ta = self.tool_offset
        e = self.wrist_d + g
        px = r * c1 + e * nx + ts * sx + ta * ax
        py = r * s1 + e * ny + ts * sy + ta * ay
        pz = self.pivot_z + k * d2 + e * nz + ts * sz + ta * az
        return np.array(
            [[nx, sx, ax, px], [ny, sy, ay, py], [nz, sz, az, pz], [0.0, 0.0, 0.0, 1.0]]
        )

    def forward_batch(self, q: np.ndarray) -> np.ndarray:
        """Vectorised :meth:`forward`: q (N, 5) -> T (N, 4, 4)."""
        q = np.asarray(q, dtype=float).reshape(-1, 5)
        t1, d2, d3, t4, t5 = q.T
        c = np.hypot(d2, d3)
        a1 = np.arccos(np.minimum(c / (2.0 * self.l), 1.0))
        beta = 0.5 * np.pi - a1 + np.arctan2(d2, d3) + t4
        c1, s1 = np.cos(t1), np.sin(t1)
        cb, sb = np.cos(beta), np.sin(beta)
        c5, s5 = np.cos(t5), np.sin(t5)
        T = np.zeros((q.shape[0], 4, 4))
        n = np.stack([sb * c1, sb * s1, cb], axis=1)
        m = np.stack([cb * c1, cb * s1, -sb], axis=1)
        w = np.stack([-s1, c1, np.zeros_like(c1)], axis=1)
        s = -c5[:, None] * w + s5[:, None] * m
        a = s5[:, None] * w + c5[:, None] * m
        r = self.pivot_r + self.k * d3
        g, ts, ta = self.tool_offset
        e = self.wrist_d + g
        G = np.stack([r * c1, r * s1, self.pivot_z + self.k * d2], axis=1)
        T[:, :3, 0], T[:, :3, 1], T[:, :3, 2] = n, s, a
        T[:, :3, 3] = G + e * n + ts * s + ta * a
        T[:, 3, 3] = 1.0
        return T

    # ------------------------------------------------------------------ inverse
    def inverse(self, T) -> np.ndarray:
        """Closed-form inverse of :meth:`forward`: T (4, 4) -> q (5,).

        Raises :class:`motion.errors.UnreachableError` with ``reason`` ``outside_reach``
        (orientation not in the arm's plane, or the linkage cannot stretch that far),
        ``singular`` (at or next to a singular configuration) or ``joint_limit``.
        """
        try:
            (nx, sx, ax, px), (ny, sy, ay, py), (nz, sz, az, pz) = T[:3].tolist() if isinstance(
                T, np.ndarray) else (list(T[0]), list(T[1]), list(T[2]))
        except (ValueError, TypeError, IndexError):
            raise MotionError(f"a tool pose must be a (4, 4) matrix, got {_shape(T)}", code="invalid_argument") from None
        if not math.isfinite(nx + sx + ax + px + ny + sy + ay + py + nz + sz + az + pz):
            # NaN fails every comparison below and would come back as a NaN "solution"
            raise MotionError("tool pose has non-finite entries", code="invalid_argument")
        g, ts, ta = self.tool_offset
        e = self.wrist_d + g
        gx = px - e * nx - ts * sx - ta * ax
        gy = py - e * ny - ts * sy - ta * ay
        gz = pz - e * nz - ts * sz - ta * az
        r = math.hypot(gx, gy)
        if r < SINGULAR_MARGIN:
            raise UnreachableError("wrist point G on the theta1 axis", reason="singular")
        c1, s1 = gx / r, gy / r
        if abs(-s1 * nx + c1 * ny) > ORIENTATION_TOL:
            raise UnreachableError(
                "orientation not reachable: the roll axis leaves the arm's vertical plane",
                reason="outside_reach",
            )
        k = self.k
        d3 = (r - self.pivot_r) / k
        d2 = (gz - self.pivot_z) / k
        c = math.hypot(d2, d3)
        two_l = 2.0 * self.l
        if c >= two_l:
            raise UnreachableError("linkage cannot stretch that far", reason="outside_reach")
        if c < SINGULAR_MARGIN or two_l - c < SINGULAR_MARGIN:
            raise UnreachableError("linkage at a singular configuration", reason="singular")
        beta = math.atan2(c1 * nx + s1 * ny, nz)
        t4 = beta - 0.5 * math.pi + math.acos(c / two_l) - math.atan2(d2, d3)
        lim = self._lim
        lo4 = lim[3][0]
        t4 = lo4 + (t4 - lo4) % TWO_PI
        if t4 > lim[3][1] + LIMIT_TOL and t4 - TWO_PI >= lo4 - LIMIT_TOL:
            t4 -= TWO_PI
        t5 = math.atan2(c1 * ay - s1 * ax, s1 * sx - c1 * sy)
        t1 = math.atan2(gy, gx)
        q = (t1, d2, d3, t4, t5)
        for i in range(5):
            if q[i] < lim[i][0] - LIMIT_TOL or q[i] > lim[i][1] + LIMIT_TOL:
                raise UnreachableError(
                    f"{JOINT_NAMES[i]} = {q[i]:.6g} outside [{lim[i][0]:.6g}, {lim[i][1]:.6g}]",
                    reason="joint_limit",
                )
        return np.array(q)

    def inverse_batch(self, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Vectorised :meth:`inverse`: T (N, 4, 4) -> (q (N, 5), ok (N,) bool).

        Rows that :meth:`inverse` would reject have ``ok == False`` (their q is NaN).
        """
        T = np.asarray(T, dtype=float)
        if T.ndim != 3 or T.shape[1:] != (4, 4):
            raise MotionError(f"tool poses must be an (N, 4, 4) array, got shape {T.shape}", code="invalid_argument")
        N = T.shape[0]
        F = np.ascontiguousarray(T).reshape(N, 16)
        q = np.empty((N, 5))
        ok = np.empty(N, dtype=bool)
        for i0 in range(0, N, BATCH_CHUNK):  # chunks stay in cache: ~2x faster than one pass
            i1 = min(N, i0 + BATCH_CHUNK)
            self._inverse_chunk(F[i0:i1], q[i0:i1], ok[i0:i1])
        q[~ok] = np.nan
        return q, ok

    def brick_reachable_batch(self, xyzyaw: np.ndarray) -> np.ndarray:
        """(N,) bool: ``inverse_batch(brick_tool_pose_batch(xyzyaw))[1]``, the same operations
        on the same values (the pose's constant entries as scalars), without the (N, 4, 4)
        poses: the planner's reach of every (stop, brick) pair (:func:`kbts.reach.reach_pairs`)."""
        b = np.asarray(xyzyaw, dtype=float).reshape(-1, 4)
        cy, sy = np.cos(b[:, 3]), np.sin(b[:, 3])
        N = b.shape[0]
        q = np.empty((N, 5))
        ok = np.empty(N, dtype=bool)
        for i0 in range(0, N, BATCH_CHUNK):
            i1 = min(N, i0 + BATCH_CHUNK)
            c_, s_ = cy[i0:i1], sy[i0:i1]
            self._inverse_parts((0.0, s_, -c_, b[i0:i1, 0], 0.0, -c_, -s_, b[i0:i1, 1], -1.0, 0.0, 0.0, b[i0:i1, 2]),
                                q[i0:i1], ok[i0:i1])
        return ok

    def _inverse_chunk(self, F: np.ndarray, q: np.ndarray, ok: np.ndarray) -> None:
        self._inverse_parts(tuple(F[:, j] for j in range(12)), q, ok)

    def _inverse_parts(self, parts, q: np.ndarray, ok: np.ndarray) -> None:
        """The closed-form IK on the first three rows of the tool poses, entry by entry
        (``parts``: nx, sx, ax, px, ny, sy, ay, py, nz, sz, az, pz; arrays or scalars)."""
        nx, sx, ax, px, ny, sy, ay, py, nz, sz, az, pz = parts
        g, ts, ta = self.tool_offset
        e = self.wrist_d + g
        if ts == 0.0 and ta == 0.0:
            gx, gy, gz = px - e * nx, py - e * ny, pz - e * nz
        else:
            gx = px - e * nx - ts * sx - ta * ax
            gy = py - e * ny - ts * sy - ta * ay
            gz = pz - e * nz - ts * sz - ta * az
        r = np.hypot(gx, gy)
        np.greater_equal(r, SINGULAR_MARGIN, out=ok)
        rinv = 1.0 / np.where(ok, r, 1.0)
        c1 = gx * rinv
        s1 = gy * rinv
        ok &= np.abs(c1 * ny - s1 * nx) <= ORIENTATION_TOL
        kinv = 1.0 / self.k
        d3 = (r - self.pivot_r) * kinv
        d2 = (gz - self.pivot_z) * kinv
        c = np.hypot(d2, d3)
        two_l = 2.0 * self.l
        ok &= (c >= SINGULAR_MARGIN) & (c <= two_l - SINGULAR_MARGIN)
        lim = self._lim
        lo4, hi4 = lim[3]
        t4 = np.arctan2(c1 * nx + s1 * ny, nz)
        t4 += np.arccos(np.minimum(c * (1.0 / two_l), 1.0))
        t4 -= np.arctan2(d2, d3)
        t4 -= 0.5 * math.pi + lo4
        np.mod(t4, TWO_PI, out=t4)
        t4 += lo4
        t4 -= np.where((t4 > hi4 + LIMIT_TOL) & (t4 - TWO_PI >= lo4 - LIMIT_TOL), TWO_PI, 0.0)
        q[:, 0] = np.arctan2(gy, gx)
        q[:, 1] = d2
        q[:, 2] = d3
        q[:, 3] = t4
        q[:, 4] = np.arctan2(c1 * ay - s1 * ax, s1 * sx - c1 * sy)
        ok &= np.all((q >= self._lo) & (q <= self._hi), axis=1)

    def unreachable_reason(self, T) -> str | None:
        """None if T is reachable, else the ``UnreachableError.reason`` inverse() would give."""
        try:
            self.inverse(T)
        except UnreachableError as exc:
            return exc.reason
        return None

    # ------------------------------------------------------------------ bricks
    @staticmethod
    def brick_tool_pose(x: float, y: float, z: float, yaw: float) -> np.ndarray:
        """Tool pose (4, 4) holding a brick centred at (x, y, z) [m], yaw [rad], gripper vertical.

        ``R = Rz(yaw) M``: roll axis n = -z, the brick's long axis along -a; theta5 = theta1 - yaw.
        The brick's own frame is ``T @ BRICK_FROM_TOOL``. A brick is symmetric under yaw + pi:
        callers may pick whichever keeps theta5 inside its range (see :meth:`brick_yaw_for`).
        """
        cy, sy = math.cos(yaw), math.sin(yaw)
        return np.array(
            [[0.0, sy, -cy, x], [0.0, -cy, -sy, y], [-1.0, 0.0, 0.0, z], [0.0, 0.0, 0.0, 1.0]]
        )

    @staticmethod
    def brick_tool_pose_batch(xyzyaw: np.ndarray) -> np.ndarray:
        """Vectorised :meth:`brick_tool_pose`: (N, 4) [x, y, z, yaw] -> (N, 4, 4)."""
        b = np.asarray(xyzyaw, dtype=float).reshape(-1, 4)
        cy, sy = np.cos(b[:, 3]), np.sin(b[:, 3])
        T = np.zeros((b.shape[0], 4, 4))
        T[:, 0, 1], T[:, 0, 2] = sy, -cy
        T[:, 1, 1], T[:, 1, 2] = -cy, -sy
        T[:, 2, 0] = -1.0
        T[:, :3, 3] = b[:, :3]
        T[:, 3, 3] = 1.0
        return T

    @staticmethod
    def tool_to_brick(T) -> tuple[float, float, float, float]:
        """(x, y, z, yaw) of the brick held at tool pose T (inverse of brick_tool_pose)."""
        T = np.asarray(T, dtype=float)
        return float(T[0, 3]), float(T[1, 3]), float(T[2, 3]), math.atan2(-T[1, 2], -T[0, 2])

    @staticmethod
    def brick_yaw_for(x: float, y: float, yaw: float) -> float:
        """The yaw equivalent to ``yaw`` for a symmetric brick (yaw or yaw + pi, wrapped to
        (-pi, pi]) that makes the roll theta5 = theta1 - yaw smallest, theta1 ~ atan2(y, x)."""
        t1 = math.atan2(y, x)
        best = None
        for cand in (yaw, yaw + math.pi):
            t5 = math.remainder(t1 - cand, TWO_PI)
            if best is None or abs(t5) < best[0]:
                best = (abs(t5), math.remainder(cand, TWO_PI))
        return best[1]

    # ------------------------------------------------------------------ differential
    def jacobian(self, q) -> np.ndarray:
        """Geometric Jacobian (6, 5) of the tool point P: rows [v (m/s); omega (rad/s)],
        in the arm base frame, per joint rate [rad/s or m/s]."""
        return self.jacobian_at(q, self.forward(q))

    def jacobian_at(self, q, T) -> np.ndarray:
        """:meth:`jacobian` at ``q`` given its tool pose ``T`` (4, 4) = ``forward(q)`` (a caller
        that has it, RMRC, saves working it out again: the same numbers)."""
        t1, d2, d3, t4, t5 = _joints(q)
        c = math.hypot(d2, d3)
        four_l2 = 4.0 * self.l * self.l
        root = math.sqrt(max(four_l2 - c * c, 0.0))
        if c < 1e-12 or root < 1e-12:
            raise UnreachableError("linkage singular: Jacobian undefined", reason="singular")
        # beta = pi/2 - alpha1 + alpha2 + theta4
        db2 = d2 / (c * root) + d3 / (c * c)  # d beta / d d2
        db3 = d3 / (c * root) - d2 / (c * c)  # d beta / d d3
        T = T.tolist()
        nx, ny, nz = T[0][0], T[1][0], T[2][0]
        px, py, pz = T[0][3], T[1][3], T[2][3]
        c1, s1 = math.cos(t1), math.sin(t1)
        k = self.k
        r = self.pivot_r + k * d3
        # r_PG = P - G ; w x r_PG with w = (-s1, c1, 0)
        rx, ry, rz = px - r * c1, py - r * s1, pz - (self.pivot_z + k * d2)
        wrx, wry, wrz = c1 * rz, s1 * rz, -s1 * ry - c1 * rx
        # r_PH = P - H = r_PG - d n ; n x r_PH
        d = self.wrist_d
        hx, hy, hz = rx - d * nx, ry - d * ny, rz - d * nz
        nrx, nry, nrz = ny * hz - nz * hy, nz * hx - nx * hz, nx * hy - ny * hx
        return np.array([
            [-py, db2 * wrx, k * c1 + db3 * wrx, wrx, nrx],
            [px, db2 * wry, k * s1 + db3 * wry, wry, nry],
            [0.0, k + db2 * wrz, db3 * wrz, wrz, nrz],
            [0.0, -db2 * s1, -db3 * s1, -s1, nx],
            [0.0, db2 * c1, db3 * c1, c1, ny],
            [1.0, 0.0, 0.0, 0.0, nz],
        ])

    def manipulability(self, q, length: float = 1.0) -> float:
        """Smallest singular value of J with the angular rows scaled by ``length`` [m]."""
        J = self.jacobian(q)
        J[3:] *= length
        return float(np.linalg.svd(J, compute_uv=False)[-1])

    def singularity(self, q, margin: float = SINGULAR_MARGIN) -> str | None:
        """Name of the singularity q is at or within ``margin`` [m] of, else None:
        ``linkage_stretched`` (c -> 2l), ``linkage_folded`` (c -> 0), ``wrist_on_axis``."""
        _, d2, d3, _, _ = _joints(q)
        c = math.hypot(d2, d3)
        if 2.0 * self.l - c < margin:
            return "linkage_stretched"
        if c < margin:
            return "linkage_folded"
        if abs(self.pivot_r + self.k * d3) < margin:
            return "wrist_on_axis"
        return None

    def is_singular(self, q, margin: float = SINGULAR_MARGIN) -> bool:
        """True if q is at or within ``margin`` [m] of a singular configuration."""
        return self.singularity(q, margin) is not None

    def within_limits(self, q, tol: float = LIMIT_TOL) -> bool:
        """True if every joint of q is inside its range (+- tol)."""
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= self.joint_limits[:, 0] - tol) and np.all(q <= self.joint_limits[:, 1] + tol))


BRICK_FROM_TOOL = np.array(
    [[0.0, 0.0, -1.0, 0.0], [0.0, -1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
)  # M: brick frame (x long axis, z up) = tool frame @ M; P is the brick centre


def _shape(x) -> str:
    """A value's shape for a message: ``(3, 3)``, or its type when it has none."""
    try:
        return str(np.shape(x))
    except (ValueError, TypeError):
        return type(x).__name__


def _joints(q) -> tuple[float, float, float, float, float]:
    """q as five floats [rad, m, m, rad, rad]; a MotionError (``invalid_argument``) otherwise."""
    try:
        t1, d2, d3, t4, t5 = q
        return float(t1), float(d2), float(d3), float(t4), float(t5)
    except (ValueError, TypeError):
        raise MotionError(f"joints must be 5 numbers [theta1, d2, d3, theta4, theta5], got {_shape(q)}",
                          code="invalid_argument") from None
