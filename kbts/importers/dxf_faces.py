"""The DXF face-line form (how architects draw): parallel face lines paired into walls, gaps
into openings (see :mod:`kbts.importers.dxf` for the convention)."""
from __future__ import annotations

import bisect
import logging
import math
from dataclasses import dataclass, field

import numpy as np

from kbts.importers.cad_common import CadImportError, ImportOptions, r, unique_id
from kbts.importers.dxf_model import (
    INSERT_TOL,
    MAX_FACE_SEGMENTS,
    TOL_ANGLE,
    TOL_LEN,
    _Drawing,
    _Insert,
    _Label,
    _length_value,
    _opening_heights,
    _Seg,
    _wall_doc,
    _wall_fields,
)

log = logging.getLogger(__name__)

# ---------------------------------------------------------------- face-line form

@dataclass
class _Line:
    """Collinear face segments: direction d, normal offset c, intervals along d [m]."""

    d: np.ndarray
    c: float
    segs: list[tuple[float, float, _Seg]]
    intervals: list[list[float]] = field(default_factory=list)  # merged, sorted [t0, t1]

    def merge(self) -> None:
        self.segs.sort(key=lambda x: min(x[0], x[1]))
        self.seg_lo = np.array([min(a, b) for a, b, _ in self.segs])
        iv = sorted((min(a, b), max(a, b)) for a, b, _ in self.segs)
        out: list[list[float]] = []
        for a, b in iv:
            if out and a <= out[-1][1] + TOL_LEN:
                out[-1][1] = max(out[-1][1], b)
            else:
                out.append([a, b])
        self.intervals = out
        self.iv_lo = np.array([a for a, _ in out])
        self.iv_hi = np.array([b for _, b in out])

    def intervals_in(self, lo: float, hi: float) -> list[list[float]]:
        """The merged intervals that reach into [lo, hi] (binary search: lines can be long)."""
        i = int(np.searchsorted(self.iv_hi, lo - TOL_LEN))
        j = int(np.searchsorted(self.iv_lo, hi + TOL_LEN, side="right"))
        return self.intervals[i:j]

    def segs_in(self, lo: float, hi: float) -> list[_Seg]:
        """The segments lying within [lo, hi]."""
        j = int(np.searchsorted(self.seg_lo, hi + TOL_LEN, side="right"))
        i = int(np.searchsorted(self.seg_lo, lo - TOL_LEN))
        return [sg for a, b, sg in self.segs[i:j] if max(a, b) <= hi + TOL_LEN]

    def runs(self, max_gap: float) -> list[tuple[float, float]]:
        out: list[list[float]] = []
        for a, b in self.intervals:
            if out and a - out[-1][1] <= max_gap + TOL_LEN:
                out[-1][1] = b
            else:
                out.append([a, b])
        return [(a, b) for a, b in out]


def _lines(segments: list[_Seg]) -> list[_Line]:
    """Group segments into collinear lines (sort by angle, then by offset)."""
    rows = []
    for seg in segments:
        v = seg.b - seg.a
        length = float(np.hypot(*v))
        if length < TOL_LEN:
            continue
        theta = math.atan2(v[1], v[0]) % math.pi
        rows.append((theta, seg))
    rows.sort(key=lambda x: x[0])
    groups: list[list[tuple[float, _Seg]]] = []
    for theta, seg in rows:
        if groups and theta - groups[-1][-1][0] < TOL_ANGLE:
            groups[-1].append((theta, seg))
        else:
            groups.append([(theta, seg)])
    if len(groups) > 1 and groups[0][0][0] + math.pi - groups[-1][-1][0] < TOL_ANGLE:
        groups[0] = [(t - math.pi, s_) for t, s_ in groups.pop()] + groups[0]
    out: list[_Line] = []
    for g in groups:
        theta = float(np.mean([t for t, _ in g]))
        d = np.array([math.cos(theta), math.sin(theta)])
        if d[0] < -1e-12 or (abs(d[0]) <= 1e-12 and d[1] < 0):
            d = -d
        n = np.array([-d[1], d[0]])
        items = sorted(((float(seg.a @ n), seg) for _, seg in g), key=lambda x: x[0])
        cur: list[tuple[float, _Seg]] = []
        for c, seg in items:
            if cur and c - cur[-1][0] > TOL_LEN:
                out.append(_make_line(d, cur))
                cur = []
            cur.append((c, seg))
        if cur:
            out.append(_make_line(d, cur))
    return out


def _make_line(d: np.ndarray, items) -> _Line:
    c = float(np.mean([c for c, _ in items]))
    line = _Line(d, c, [(float(seg.a @ d), float(seg.b @ d), seg) for _, seg in items])
    line.merge()
    return line


@dataclass
class _FWall:
    """A wall found from a pair of face lines. Everything is measured in the first face
    line's frame: ``d`` its direction, ``n`` the left normal, ``c`` the centre line's offset
    along ``n``, ``[s, e]`` the span along ``d`` [m]; ``flipped`` when the wall runs along -d."""

    d: np.ndarray
    n: np.ndarray
    c: float
    thickness: float
    s: float
    e: float
    faces: tuple  # ((_Line, (t0, t1)), (_Line, (t0, t1))): the face lines and their extents
    segs: list[_Seg]
    labels: list[_Label] = field(default_factory=list)
    flipped: bool = False

    def point(self, t: float) -> np.ndarray:
        return self.d * t + self.n * self.c

    @property
    def ends(self) -> tuple[np.ndarray, np.ndarray]:
        a, b = self.point(self.s), self.point(self.e)
        return (b, a) if self.flipped else (a, b)

    def contains(self, p: np.ndarray, tol: float = TOL_LEN, widen: bool = True) -> bool:
        """Whether p lies in the footprint (the span widened by half a thickness: corners)."""
        t = float(p @ self.d)
        lat = float(p @ self.n) - self.c
        ext = self.thickness / 2 if widen else 0.0
        return abs(lat) <= self.thickness / 2 + tol and self.s - ext - tol <= t <= self.e + ext + tol

    def crossing(self, o: "_FWall") -> float | None:
        """Parameter t on this centre line where o's centre line (within o's span) crosses it."""
        den = float(self.d @ o.n)
        if abs(den) < TOL_ANGLE:
            return None
        t = (o.c - float((self.n * self.c) @ o.n)) / den
        to = float(self.point(t) @ o.d)
        return t if o.s - TOL_LEN <= to <= o.e + TOL_LEN else None


class _Index:
    """The walls' frames as arrays, for "which walls contain this point" in one numpy step."""

    def __init__(self, fw: list[_FWall]) -> None:
        self.fw = fw
        self.d = np.array([w.d for w in fw]).reshape(-1, 2)
        self.n = np.array([w.n for w in fw]).reshape(-1, 2)
        self.c = np.array([w.c for w in fw])
        self.t = np.array([w.thickness for w in fw])
        self.refresh()

    def refresh(self) -> None:
        self.s = np.array([w.s for w in self.fw])
        self.e = np.array([w.e for w in self.fw])

    def containing(self, p: np.ndarray, tol: float = TOL_LEN, widen: bool = True) -> np.ndarray:
        """Indices of the walls whose footprint holds p (see :meth:`_FWall.contains`)."""
        if not self.fw:
            return np.zeros(0, int)
        t = self.d @ p
        lat = self.n @ p - self.c
        ext = self.t / 2 if widen else 0.0
        ok = (np.abs(lat) <= self.t / 2 + tol) & (t >= self.s - ext - tol) & (t <= self.e + ext + tol)
        return np.flatnonzero(ok)


def _pair(lines: list[_Line], opts: ImportOptions) -> list[_FWall]:
    """Greedy pairing of face lines into walls, nearest pair first.

    Candidates are runs (intervals joined across gaps up to ``max_opening_width``) of two
    parallel lines ``min_thickness..max_thickness`` apart that overlap by more than that
    distance. A face may reach past its partner by at most ``max_thickness`` (the outer face
    at a corner); intervals further away belong to something else (a collinear end cap).
    A stretch of a line serves one wall only.
    """
    cands = []
    runs = {id(line): line.runs(opts.max_opening_width) for line in lines}
    groups: list[list[_Line]] = []
    for line in lines:
        for g in groups:
            dv = g[0].d
            if abs(dv[0] * line.d[1] - dv[1] * line.d[0]) < TOL_ANGLE and dv @ line.d > 0:
                g.append(line)
                break
        else:
            groups.append([line])
    for group in groups:
        group.sort(key=lambda x: x.c)
        cs = [x.c for x in group]
        for la in group:
            j0 = int(np.searchsorted(cs, la.c + opts.min_thickness - TOL_LEN))
            j1 = int(np.searchsorted(cs, la.c + opts.max_thickness + TOL_LEN, side="right"))
            for lb in group[j0:j1]:
                dist = lb.c - la.c
                ras, rbs = runs[id(la)], runs[id(lb)]
                i = j = 0
                while i < len(ras) and j < len(rbs):  # sorted, disjoint runs: a merge walk
                    ra, rb = ras[i], rbs[j]
                    ov = min(ra[1], rb[1]) - max(ra[0], rb[0])
                    if ov > dist:
                        cands.append((round(dist, 6), -ov, la, ra, lb, rb))
                    if ra[1] < rb[1]:
                        i += 1
                    else:
                        j += 1
    cands.sort(key=lambda x: (x[0], x[1]))
    used: dict[int, list[tuple[float, float]]] = {}
    walls: list[_FWall] = []

    def clip(line: _Line, run, lo: float, hi: float):
        ivs = [(max(a, lo), min(b, hi)) for a, b in line.intervals_in(max(lo, run[0]), min(hi, run[1]))
               if run[0] - TOL_LEN <= a and b <= run[1] + TOL_LEN and b > lo and a < hi]
        return (min(a for a, _ in ivs), max(b for _, b in ivs)) if ivs else None

    def taken(line: _Line, lo: float, hi: float) -> bool:
        iv = used.get(id(line))
        if not iv:
            return False
        k = bisect.bisect_left(iv, (lo, -math.inf))  # sorted by start; check the neighbours
        return any(min(hi, b) - max(lo, a) > TOL_LEN for a, b in iv[max(0, k - 2): k + 2])

    for dist, _, la, ra, lb, rb in cands:
        o0, o1 = max(ra[0], rb[0]), min(ra[1], rb[1])
        if taken(la, o0, o1) or taken(lb, o0, o1):
            continue
        ea = clip(la, ra, o0 - opts.max_thickness, o1 + opts.max_thickness)
        eb = clip(lb, rb, o0 - opts.max_thickness, o1 + opts.max_thickness)
        if ea is None or eb is None:
            continue
        bisect.insort(used.setdefault(id(la), []), ea)
        bisect.insort(used.setdefault(id(lb), []), eb)
        n = np.array([-la.d[1], la.d[0]])
        segs = la.segs_in(*ea) + lb.segs_in(*eb)
        walls.append(_FWall(la.d, n, (la.c + lb.c) / 2, lb.c - la.c, (ea[0] + eb[0]) / 2,
                            (ea[1] + eb[1]) / 2, ((la, ea), (lb, eb)), segs))
    return walls


def _gaps(line: _Line, extent: tuple[float, float]) -> list[tuple[float, float]]:
    """Gaps between a line's intervals inside ``extent``."""
    out = []
    prev = None
    for a, b in line.intervals_in(*extent):
        if b < extent[0] - TOL_LEN or a > extent[1] + TOL_LEN:
            continue
        if prev is not None and a - prev > TOL_LEN:
            out.append((prev, a))
        prev = b if prev is None else max(prev, b)
    return out


def _intersect(g1, g2):
    out = []
    for a0, a1 in g1:
        for b0, b1 in g2:
            lo, hi = max(a0, b0), min(a1, b1)
            if hi - lo > TOL_LEN:
                out.append((lo, hi))
    return out


def _guess_form(d: _Drawing, opts: ImportOptions) -> str:
    if any(seg.width > 0 for seg in d.segments) or len(d.segments) > MAX_FACE_SEGMENTS:
        return "centre"
    total = sum(float(np.hypot(*(sg.b - sg.a))) for sg in d.segments)
    if total <= 0:
        return "centre"
    walls = _pair(_lines(d.segments), opts)
    paired = sum(float(np.hypot(*(sg.b - sg.a))) for w in walls for sg in w.segs)
    return "faces" if paired >= 0.5 * total else "centre"


class _FaceForm:
    def __init__(self, d: _Drawing, opts: ImportOptions, warnings: list[str], table) -> None:
        self.d, self.opts, self.warnings, self.table = d, opts, warnings, table

    def walls(self) -> list[dict]:
        d = self.d
        if len(d.segments) > MAX_FACE_SEGMENTS:
            raise CadImportError(f"{len(d.segments)} face segments are more than the face form "
                                 f"handles ({MAX_FACE_SEGMENTS}); use centre lines", code="too_many_entities")
        fw = _pair(_lines(d.segments), self.opts)
        self.index = _Index(fw)
        self.report_unpaired(fw)
        self.snap_junctions(fw)
        self.index.refresh()
        fw = self.split_by_labels(fw)
        self.index = _Index(fw)
        docs = self.documents(fw)
        for ins in d.inserts:
            if not ins.used:
                self.warnings.append(f"INSERT {ins.handle} ({ins.kind}): not in an opening of a wall; ignored")
        return docs

    def report_unpaired(self, fw: list[_FWall]) -> None:
        paired = {id(sg) for w in fw for sg in w.segs}
        bad = [sg.handle for sg in self.d.segments if id(sg) not in paired and not
               np.intersect1d(self.index.containing(sg.a), self.index.containing(sg.b)).size]
        if bad:
            uniq = list(dict.fromkeys(bad))
            self.warnings.append(f"{len(uniq)} wall-layer entit{'y' if len(uniq) == 1 else 'ies'} "
                                 f"could not be paired into walls and were skipped: handles "
                                 + ", ".join(uniq[:20]) + (" ..." if len(uniq) > 20 else ""))

    def snap_junctions(self, fw: list[_FWall]) -> None:
        """Carry an end that butts against another wall's face to that wall's centre line."""
        ends = np.array([q for o in fw for q in (o.point(o.s), o.point(o.e))]).reshape(-1, 2)
        for i, w in enumerate(fw):
            for end in ("s", "e"):
                p = w.point(getattr(w, end))
                near = np.flatnonzero(np.hypot(*(ends - p).T) < TOL_LEN) // 2
                if np.any(near != i):
                    continue  # an L corner: already a shared end
                for j in self.index.containing(p, tol=1e-3, widen=False):
                    o = fw[j]
                    if o is w or abs(float(w.d @ o.n)) < TOL_ANGLE:
                        continue
                    lat = float(p @ o.n) - o.c
                    if abs(abs(lat) - o.thickness / 2) < 1e-3 and \
                            o.s - TOL_LEN <= float(p @ o.d) <= o.e + TOL_LEN:
                        t = w.crossing(o)
                        if t is not None:
                            setattr(w, end, t)
                            break

    def split_by_labels(self, fw: list[_FWall]) -> list[_FWall]:
        """Give each wall its labels; a wall holding several is split at the junctions
        (other walls' centre lines) between them, one label per piece."""
        for lab in self.d.labels:
            hits = [fw[j] for j in self.index.containing(lab.p, widen=False)]
            if hits:  # at a junction: the wall the label reads along, then the nearest
                best = max(hits, key=lambda w: (round(abs(float(lab.direction @ w.d)), 3),
                                                -abs(float(lab.p @ w.n) - w.c)))
                best.labels.append(lab)
            else:
                self.warnings.append(f"label {lab.text!r} ({lab.handle}) on the wall layer lies "
                                     "in no wall; ignored")
        out: list[_FWall] = []
        for w in fw:
            labs = sorted(w.labels, key=lambda lab: float(lab.p @ w.d))
            if len(labs) <= 1:
                out.append(w)
                continue
            cuts = sorted(t for o in fw if o is not w for t in [w.crossing(o)]
                          if t is not None and w.s + TOL_LEN < t < w.e - TOL_LEN)
            gaps = self.unmarked_gaps(fw, w)
            pieces, start, current = [], w.s, [labs[0]]
            for la_, lb_ in zip(labs, labs[1:]):
                ta, tb = float(la_.p @ w.d), float(lb_.p @ w.d)
                mid = (ta + tb) / 2
                free = [g for g in gaps if ta < g[0] and g[1] < tb]
                between = [t for t in cuts if ta < t < tb]
                if free:  # two named walls on one line with a gap between them
                    _, _, end, nxt = min(free, key=lambda g: abs((g[0] + g[1]) / 2 - mid))
                    pieces.append((start, end, current))
                    start, current = nxt, [lb_]
                elif between:  # two walls meeting at a junction (a crossing or a T)
                    cut = min(between, key=lambda t: abs(t - mid))
                    pieces.append((start, cut, current))
                    start, current = cut, [lb_]
                else:
                    self.warnings.append(f"labels {la_.text!r} and {lb_.text!r} lie in one wall with "
                                         f"no junction or gap between them; {la_.text!r} names it")
            pieces.append((start, w.e, current))
            for s0, e0, labels in pieces:
                segs = [sg for sg in w.segs if min(float(sg.a @ w.d), float(sg.b @ w.d)) < e0 - TOL_LEN
                        and max(float(sg.a @ w.d), float(sg.b @ w.d)) > s0 + TOL_LEN]
                out.append(_FWall(w.d, w.n, w.c, w.thickness, s0, e0, w.faces, segs, labels))
        return out

    def unmarked_gaps(self, fw: list[_FWall], w: _FWall) -> list[tuple[float, float, float, float]]:
        """Gaps through both faces of w with no opening block in them and no wall crossing
        there: ``(lo, hi, end, start)`` along w.d [m], where ``end``/``start`` are the centre-line
        ends of the walls before and after the gap (the means of the two faces' ends)."""
        (la, ea), (lb, eb) = w.faces
        ga, gb = _gaps(la, ea), _gaps(lb, eb)
        out = []
        for lo, hi in _intersect(ga, gb):
            if any(lo - INSERT_TOL <= float(ins.p @ w.d) <= hi + INSERT_TOL and
                   abs(float(ins.p @ w.n) - w.c) <= w.thickness / 2 + INSERT_TOL
                   for ins in self.d.inserts) or self.junction_at(fw, w, lo, hi):
                continue
            a = next(g for g in ga if g[0] - TOL_LEN <= lo and hi <= g[1] + TOL_LEN)
            b = next(g for g in gb if g[0] - TOL_LEN <= lo and hi <= g[1] + TOL_LEN)
            out.append((lo, hi, (a[0] + b[0]) / 2, (a[1] + b[1]) / 2))
        return out

    def documents(self, fw: list[_FWall]) -> list[dict]:
        """Plan walls: labelled ones in the order of their labels, then the others by position."""
        order = {id(lab): i for i, lab in enumerate(self.d.labels)}
        labelled = sorted((w for w in fw if w.labels), key=lambda w: order[id(w.labels[0])])
        others = sorted((w for w in fw if not w.labels),
                        key=lambda w: (round(min(w.point(w.s)[1], w.point(w.e)[1]), 6),
                                       round(min(w.point(w.s)[0], w.point(w.e)[0]), 6)))
        used: set[str] = set()
        used_o: set[str] = set()
        docs = []
        s_, opts = self.d.scale, self.opts
        for k, w in enumerate(labelled + others):
            lab = w.labels[0] if w.labels else None
            if lab is not None:
                w.flipped = float(lab.direction @ w.d) < 0
            xd: dict[str, str] = {}
            for seg in w.segs:
                for key, v in seg.xdata.items():
                    xd.setdefault(key, v)
            if lab is not None:
                xd.update(lab.xdata)
            handle = lab.handle if lab else (w.segs[0].handle if w.segs else "?")
            wid = unique_id(lab.text if lab is not None else f"W{k + 1}", used)
            h = _length_value(xd, "height", s_, self.warnings, handle) \
                or max((sg.extrusion for sg in w.segs), default=0.0) or opts.height
            z = _length_value(xd, "base_z", s_, self.warnings, handle)
            z = z if z is not None else (min(sg.z for sg in w.segs) if w.segs else opts.base_z)
            a, b = w.ends
            doc = _wall_doc(wid, a, b, z, h, w.thickness,
                            _wall_fields(xd, self.table, s_, self.warnings, handle))
            doc["openings"] = self.openings(w, fw, wid, h, used_o)
            doc["source"] = ",".join(sorted({str(sg.handle) for sg in w.segs}))[:200] or wid
            docs.append(doc)
        return docs

    def junction_at(self, fw: list[_FWall], w: _FWall, lo: float, hi: float) -> bool:
        """Whether another wall meets w's centre line inside [lo, hi] (a T or a crossing)."""
        p = w.point((lo + hi) / 2)
        return any(fw[j] is not w for j in self.index.containing(p, tol=1e-3))

    def openings(self, w: _FWall, fw: list[_FWall], wid: str, height: float, used_o: set[str]) -> list[dict]:
        s_, opts = self.d.scale, self.opts
        (la, ea), (lb, eb) = w.faces
        ga = [g for g in _gaps(la, ea) if w.s < (g[0] + g[1]) / 2 < w.e]
        gb = [g for g in _gaps(lb, eb) if w.s < (g[0] + g[1]) / 2 < w.e]
        both = [g for g in _intersect(ga, gb) if not self.junction_at(fw, w, *g)]
        for lo, hi in ga + gb:
            if not any(lo - TOL_LEN <= x0 and x1 <= hi + TOL_LEN for x0, x1 in both) and \
                    not self.junction_at(fw, w, lo, hi):
                self.warnings.append(f"wall {wid}: a gap in one face only, {lo - w.s:.3f}..{hi - w.s:.3f} m "
                                     "along it, where no wall joins; ignored")
        length = w.e - w.s
        out = []
        for lo, hi in both:
            o0, o1 = (w.e - hi, w.e - lo) if w.flipped else (lo - w.s, hi - w.s)
            ins = self.insert_in(w, lo, hi)
            kind = ins.kind if ins else "opening"
            width = o1 - o0
            if ins is not None and ins.attribs.get("WIDTH", "").strip():
                try:
                    wv = float(ins.attribs["WIDTH"]) * s_
                    if abs(wv - width) > 1e-3:
                        self.warnings.append(f"INSERT {ins.handle}: WIDTH {wv:.4f} m differs from the "
                                             f"gap of {width:.4f} m in the faces; the gap is used")
                except ValueError:  # a WIDTH that is not a number: say so, the gap decides anyway
                    self.warnings.append(f"INSERT {ins.handle}: WIDTH {ins.attribs['WIDTH']!r} is not a number; "
                                         "the gap in the faces is used")
            hs = _opening_heights(ins, kind, opts, s_, self.warnings)
            if hs is None:
                continue
            if ins is None:
                self.warnings.append(f"wall {wid}: an opening at {o0:.3f} m without a DOOR/WINDOW "
                                     f"block; sill {hs[0]} m and head {hs[1]} m assumed")
            if o0 < -TOL_LEN or o1 > length + TOL_LEN:
                continue
            oid = unique_id((ins.attribs.get("ID") if ins else None) or f"O{len(used_o) + 1}", used_o)
            out.append({"id": oid, "kind": kind, "offset": r(max(o0, 0.0)), "width": r(width),
                        "sill": r(hs[0]), "head": r(hs[1])})
        out.sort(key=lambda o: o["offset"])
        return out

    def insert_in(self, w: _FWall, lo: float, hi: float) -> _Insert | None:
        """The nearest unused opening insert in the gap [lo, hi] (drawn blocks often sit on a
        jamb or a face: ``INSERT_TOL`` either way)."""
        best, best_d = None, math.inf
        for ins in self.d.inserts:
            if ins.used:
                continue
            t = float(ins.p @ w.d)
            lat = float(ins.p @ w.n) - w.c
            if lo - INSERT_TOL <= t <= hi + INSERT_TOL and abs(lat) <= w.thickness / 2 + INSERT_TOL:
                dist = abs(t - (lo + hi) / 2) + abs(lat)
                if dist < best_d:
                    best, best_d = ins, dist
        if best is not None:
            best.used = True
        return best
