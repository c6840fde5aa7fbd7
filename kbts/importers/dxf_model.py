"""The DXF reader's model: what a drawing is read into (segments, opening inserts, labels),
its constants, and the helpers both wall forms share (XDATA lengths, wall fields, opening
heights, the wall record). Lengths in metres unless a name says drawing units."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from kbts.importers.cad_common import ImportOptions, map_material, r

APPID = "WALLBUILDER"
TOL_LEN = 1e-4  # [m] coincidence of points/lines in a drawing (0.1 mm)
TOL_ANGLE = 1e-5  # [rad] parallelism
#: block-name prefixes (upper case) of opening inserts -> kind (English and German names)
OPENING_PREFIXES = (("DOOR", "door"), ("TUER", "door"), ("TÜR", "door"), ("WINDOW", "window"),
                    ("WIN", "window"), ("FENSTER", "window"), ("OPENING", "opening"))
INSERT_TOL = 0.05  # [m] face form: how far outside its gap a door/window insert may sit
#: $INSUNITS code -> metres per drawing unit
INSUNITS = {1: 0.0254, 2: 0.3048, 4: 0.001, 5: 0.01, 6: 1.0, 14: 0.1}
UNIT_NAMES = {"mm": 0.001, "cm": 0.01, "dm": 0.1, "m": 1.0, "in": 0.0254, "ft": 0.3048}
JOINT_KEYS = ("bed_joint", "head_joint", "head_joint_tolerance")  # XDATA lengths, drawing units
MAX_FACE_SEGMENTS = 50_000  # the face pairing is O(n log n) + O(pairs); beyond this: an error


@dataclass
class _Seg:
    a: np.ndarray  # (2,) [m]
    b: np.ndarray  # (2,) [m]
    handle: str
    z: float  # [m]
    extrusion: float  # [m] the entity's DXF thickness (a wall height), 0 if none
    width: float  # [m] polyline width, 0 if none
    layer: str
    xdata: dict[str, str]


@dataclass
class _Insert:
    kind: str
    p: np.ndarray
    handle: str
    attribs: dict[str, str]
    used: bool = False


@dataclass
class _Label:
    text: str
    p: np.ndarray
    direction: np.ndarray
    handle: str
    xdata: dict[str, str]


@dataclass
class _Drawing:
    segments: list[_Seg] = field(default_factory=list)
    inserts: list[_Insert] = field(default_factory=list)
    labels: list[_Label] = field(default_factory=list)
    scale: float = 0.001
    layer: str = "WALLS"  # the wall layer read


# ---------------------------------------------------------------- shared wall helpers

def _length_value(xd: dict[str, str], key: str, scale: float, warnings: list[str], handle: str):
    if key not in xd:
        return None
    try:
        v = float(xd[key]) * scale
    except ValueError:
        warnings.append(f"entity {handle}: XDATA {key}={xd[key]!r} is not a number; ignored")
        return None
    if not math.isfinite(v):
        warnings.append(f"entity {handle}: XDATA {key} is not finite; ignored")
        return None
    return v


def _wall_fields(xd: dict[str, str], table, scale: float = 1.0,
                 warnings: list[str] | None = None, handle: str = "?") -> dict[str, Any]:
    out: dict[str, Any] = {k: xd[k] for k in ("bond", "brick", "mortar") if xd.get(k)}
    for key in JOINT_KEYS:
        v = _length_value(xd, key, scale, warnings if warnings is not None else [], handle)
        if v is not None and v >= 0:
            out[key] = r(v)
    if "brick" not in out and xd.get("material"):
        brick = map_material([xd["material"]], table)
        if brick:
            out["brick"] = brick
        else:
            out["_material"] = xd["material"]  # classified by kbts.importers.dxf_masonry
    return out


def _opening_heights(ins: _Insert | None, kind: str, opts: ImportOptions, scale: float,
                     warnings: list[str]) -> tuple[float, float] | None:
    od = opts.openings
    sill = {"door": 0.0, "window": od.window_sill}.get(kind, od.opening_sill)
    head = {"door": od.door_head, "window": od.window_head}.get(kind, od.opening_head)
    if ins is None:
        return sill, head
    vals = {}
    for key in ("SILL", "HEAD"):
        if key in ins.attribs and ins.attribs[key].strip():
            try:
                v = float(ins.attribs[key]) * scale
            except ValueError:
                warnings.append(f"INSERT {ins.handle}: attribute {key}={ins.attribs[key]!r} "
                                "is not a number; skipped")
                return None
            if not math.isfinite(v):
                warnings.append(f"INSERT {ins.handle}: attribute {key} is not finite; skipped")
                return None
            vals[key] = v
    return vals.get("SILL", sill), vals.get("HEAD", head)


def _wall_doc(wid, a, b, base_z, height, thickness, fields_) -> dict:
    return {"id": wid, "start": [r(a[0]), r(a[1])], "end": [r(b[0]), r(b[1])],
            "base_z": r(base_z), "height": r(height), "thickness": r(thickness),
            **fields_, "openings": []}
