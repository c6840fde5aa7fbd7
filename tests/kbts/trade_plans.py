"""Plans and checks shared by the trade-rule tests (issue 15: test_trade_*.py): a plan document
of a few walls, the tolerances, the UK brick's sizes, and whether walls' bricks overlap."""
from __future__ import annotations

import numpy as np
import shapely

TOL_LEN = 1e-4  # 0.1 mm [m]
TOL_AREA = 1e-8  # 0.01 cm^2 [m^2]
L_BRICK, W_BRICK, J = 0.215, 0.1025, 0.010  # UK brick length, width, nominal joint [m]
CLOSER = (W_BRICK - J) / 2  # queen closer along the wall [m]


def plan_doc(walls, brick="uk-215x102.5x65", thickness=102.5, bond="stretcher"):
    """A plan document (mm) of ``walls`` with the given default brick, leaf thickness and bond."""
    return {"units": "mm", "defaults": {"brick": brick, "mortar": "m4", "thickness": thickness, "bond": bond},
            "walls": walls}


def footprints_overlap(layout) -> list[tuple[str, str]]:
    """Pairs of bricks of different walls whose boxes intersect (any orientation), by course
    height: each brick's plan rectangle from its centre, yaw and extents (a piece cut on the
    skew: its outline)."""
    t = layout.bricks
    out = []
    ext = np.where(t.header, t.across, t.along), np.where(t.header, t.along, t.across)
    c, s = np.cos(t.yaw), np.sin(t.yaw)
    from kbts.skew import is_cut, outlines

    skew = is_cut(t.cut, len(t))
    zr = np.round(t.z, 5)  # course levels (the gauge rod's are not whole mm)
    for z in np.unique(zr):
        idx = np.flatnonzero(zr == z)
        polys = []
        for i in idx:
            if skew[i]:  # a piece cut on the skew (an oblique junction): its true outline
                polys.append(shapely.Polygon(outlines(t, [i])[0]))
                continue
            hx, hy = ext[0][i] / 2, ext[1][i] / 2
            pts = [(t.x[i] + c[i] * a - s[i] * b, t.y[i] + s[i] * a + c[i] * b)
                   for a, b in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]
            polys.append(shapely.Polygon(pts))
        tree = shapely.STRtree(polys)
        for a, b in zip(*tree.query(polys, predicate="intersects")):
            if a < b and t.wall[idx[a]] != t.wall[idx[b]] and polys[a].intersection(polys[b]).area > TOL_AREA:
                out.append((t.id[idx[a]], t.id[idx[b]]))
    return out
