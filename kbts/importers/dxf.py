"""DXF wall plans -> a plan document, in the convention of ``docs/cad.md``.

Read with ezdxf's recover mode (``ezdxf.recover.read``), which repairs what it can of a
damaged drawing; what it repaired is reported as warnings. Two forms are understood:

**Centre-line form.** Each ``LINE`` or straight ``LWPOLYLINE``/``POLYLINE`` segment on the
wall layer (``WALLS``, option ``wall_layer``) is a wall's centre line, drawn from its start
to its end. Thickness: the polyline's constant width (or equal start/end widths), else
``thickness=`` in the entity's XDATA, else the option ``layer_thickness[layer]``, else the
option ``thickness``. Height: ``height=`` in XDATA, else the entity's DXF thickness
(extrusion), else the option ``height``. Base: ``base_z=`` in XDATA, else the entity's z /
elevation, else ``base_z``. XDATA (application ``WALLBUILDER``, group-1000 strings
``key=value``) may also give ``id``, ``bond``, ``brick``, ``mortar``, ``bed_joint``,
``head_joint``, ``head_joint_tolerance`` (drawing units) and ``material`` (a material name
mapped through ``data/materials/material_map.yaml``). Openings are block
references (``INSERT``, any layer) whose block name starts with ``DOOR``, ``WINDOW`` or
``OPENING``, inserted at the opening's centre on the wall line, with attributes ``WIDTH``
(required), ``SILL``, ``HEAD`` (defaults per kind from the option ``openings``) and ``ID``.

**Face-line form** (how architects draw): each wall is its two faces, parallel lines (or
the edges of closed polylines) on the wall layer, with gaps where the openings are. Parallel
face lines between ``min_thickness`` and ``max_thickness`` apart are paired (nearest first)
into walls: the centre line lies midway, the thickness is their distance and the ends are the
means of the two faces' ends (exact at mitred L-corners); an end that butts against another
wall's face is extended to that wall's centre line (a T-junction). A gap present in both
faces is an opening: its kind, sill and head come from a DOOR/WINDOW/OPENING insert in the
gap, else it is an ``opening`` with the option ``openings`` heights; a gap wider than
``max_opening_width`` separates two walls. Lines across a wall (end caps, jambs) are
absorbed. A ``TEXT``/``MTEXT`` on the wall layer inside a wall names it (its text is the id,
its XDATA as above) and its reading direction is the wall's start-to-end direction; without
a label walls are named W1, W2, ... and run towards +x (or +y). What cannot be paired is
reported with its entity handle.

``form`` = ``auto`` (default) picks the face form when most of the wall layer's length pairs
up into faces and no polyline carries a width; ``centre``/``faces`` force one.
Units: ``$INSUNITS`` (unitless drawings use the option ``units``, default mm, with a
warning). All results are in metres.
"""
from __future__ import annotations

import bisect
import io
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from kbts.importers import ImportResult
from kbts.importers.dxf_layers import LINE_TYPES, find_wall_layer
from kbts.importers.cad_common import (
    CadImportError,
    ImportOptions,
    check_size,
    map_material,
    material_table,
    plan_document,
    r,
    unique_id,
)

log = logging.getLogger(__name__)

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


def read_dxf_bytes(data: bytes, filename: str = "plan.dxf", **options: Any) -> tuple[dict, list[str]]:
    """Parse a DXF file's bytes into ``(plan document, warnings)`` (see :func:`read_dxf_full`)."""
    doc, warnings, _ = read_dxf_full(data, filename, **options)
    return doc, warnings


def read_dxf_full(data: bytes, filename: str = "plan.dxf", **options: Any) -> tuple[dict, list[str], dict]:
    """Parse a DXF file's bytes into ``(plan document, warnings, import summary)``.

    ``options``: see :class:`~kbts.importers.cad_common.ImportOptions` (``wall_layer``,
    ``layer_thickness``, ``thickness``, ``height``, ``base_z``, ``units``, ``form``,
    ``min_thickness``, ``max_thickness``, ``max_opening_width``, ``openings``,
    ``material_map``, ``defaults``, ``site``, ``name``, ``max_bytes``, ``max_entities``).
    Raises :class:`~kbts.importers.cad_common.CadImportError` with code ``empty_file``,
    ``file_too_large``, ``invalid_dxf``, ``too_many_entities``, ``no_wall_layer`` or
    ``no_walls``.
    """
    opts = ImportOptions.from_kwargs(options)
    check_size(data, opts, "DXF")
    warnings: list[str] = []
    data = bytes(data)
    _sniff(data)
    if not data.startswith(b"AutoCAD Binary DXF") and data.rstrip()[-3:].upper() != b"EOF":
        if not opts.allow_truncated:
            raise CadImportError("the DXF file is truncated: it does not end with 0/EOF",
                                 code="truncated_file")
        warnings.append("the DXF file does not end with EOF; it may be truncated")
    doc = _recover(data, warnings)
    drawing = _collect(doc, opts, warnings)
    table = material_table(opts.material_map)
    form = opts.form
    if form == "auto":
        form = _guess_form(drawing, opts)
    if form == "faces":
        walls = _FaceForm(drawing, opts, warnings, table).walls()
    else:
        walls = _centre_form(drawing, opts, warnings, table)
    if not walls:
        raise CadImportError(f"no usable wall on layer {drawing.layer!r}: "
                             + ("; ".join(warnings[-5:]) or "no straight segments"), code="no_walls")
    summary: dict = {}
    if opts.masonry:
        from kbts.importers.dxf_masonry import dxf_masonry

        walls, summary = dxf_masonry(walls, opts, warnings)
    return plan_document(Path(filename).stem, walls, opts), warnings, summary


def read_dxf(data: bytes, filename: str = "plan.dxf", **options: Any) -> ImportResult:
    """The ``kbts.importers`` reader for ``.dxf``: :func:`read_dxf_bytes` as an ImportResult."""
    plan, warnings, summary = read_dxf_full(data, filename, **options)
    return ImportResult(plan=plan, warnings=warnings, source_format="dxf", summary=summary)


def read_dxf_file(path: Path | str, **options: Any) -> tuple[dict, list[str]]:
    """:func:`read_dxf_bytes` on a file's content."""
    p = Path(path)
    return read_dxf_bytes(p.read_bytes(), p.name, **options)


# ---------------------------------------------------------------- reading the drawing

def _sniff(data: bytes) -> None:
    """Refuse what is plainly not a DXF before the parser sees it."""
    if data.startswith(b"AutoCAD Binary DXF"):
        return
    if b"\x00" in data[:4096]:
        raise CadImportError("not a DXF file: binary data", code="invalid_dxf")
    first = data.lstrip()[:16].split(b"\n", 1)[0].strip()
    if not first.lstrip(b"-").isdigit():
        raise CadImportError("not a DXF file: it does not start with a group code "
                             f"(starts with {first[:12]!r})", code="invalid_dxf")


def _recover(data: bytes, warnings: list[str]):
    from ezdxf import recover

    # ezdxf logs every repair of a damaged file as a warning; those reach the user as our
    # warnings (from the auditor) instead, so its logger is quietened while it reads
    ezdxf_log = logging.getLogger("ezdxf")
    level = ezdxf_log.level
    ezdxf_log.setLevel(logging.ERROR)
    try:
        doc, auditor = recover.read(io.BytesIO(data))
    # ezdxf's recover parser is the boundary to untrusted bytes: any failure inside it
    # (DXFStructureError and the plain ValueError/IndexError/... it lets through on hostile
    # input) means "this is not a readable DXF", which is the user's error, not ours.
    except Exception as exc:  # noqa: BLE001
        raise CadImportError(f"cannot read the DXF file: {type(exc).__name__}: {str(exc)[:200]}",
                             code="invalid_dxf") from None
    finally:
        ezdxf_log.setLevel(level)
    for err in list(auditor.errors)[:10]:
        warnings.append(f"DXF repair: {err.message}")
    if len(auditor.fixes) > 0:
        warnings.append(f"DXF recover mode fixed {len(auditor.fixes)} problem(s) in the file")
    return doc


def _xdata(e) -> dict[str, str]:
    try:
        if not e.has_xdata(APPID):
            return {}
        tags = e.get_xdata(APPID)
    except Exception:  # noqa: BLE001 - broken XDATA of one entity: treat as none
        return {}
    out = {}
    for tag in tags:
        if tag.code == 1000 and isinstance(tag.value, str) and "=" in tag.value:
            k, v = tag.value.split("=", 1)
            out[k.strip().lower()] = v.strip()
    return out


def _finite(*vals: float) -> bool:
    return all(math.isfinite(v) for v in vals)


def _collect(doc, opts: ImportOptions, warnings: list[str]) -> _Drawing:
    d = _Drawing()
    try:
        code = int(doc.header.get("$INSUNITS", 0) or 0)
    except (TypeError, ValueError):
        code = 0
    if code in INSUNITS:
        d.scale = INSUNITS[code]
    else:
        unit = opts.units or "mm"
        if unit not in UNIT_NAMES:
            raise CadImportError(f"unknown units {unit!r}; use one of {sorted(UNIT_NAMES)}",
                                 code="invalid_options", path="units")
        d.scale = UNIT_NAMES[unit]
        if not opts.units:
            warnings.append(f"the drawing has no supported $INSUNITS ({code}); assuming millimetres")
    s = d.scale
    msp = doc.modelspace()
    wall_layer = opts.wall_layer
    if wall_layer is None:
        counts: dict[str, int] = {}
        for k, e in enumerate(msp):
            if k > opts.max_entities:
                break
            try:
                if e.dxftype() in LINE_TYPES:
                    name = str(e.dxf.get("layer", "0"))
                    counts[name] = counts.get(name, 0) + 1
            except Exception:  # noqa: BLE001 - a damaged entity is reported in the main pass
                continue
        found = find_wall_layer(counts)
        wall_layer = found[0] if found else "WALLS"
        if found and found[1]:
            warnings.append(found[1])
    d.layer = wall_layer
    layer = wall_layer.upper()
    n = 0
    layers_seen: set[str] = set()
    ignored: dict[str, int] = {}
    on_layer = 0
    for e in msp:
        n += 1
        if n > opts.max_entities:
            raise CadImportError(f"the drawing has more than {opts.max_entities} entities",
                                 code="too_many_entities")
        try:
            etype = e.dxftype()
            elayer = str(e.dxf.get("layer", "0"))
            layers_seen.add(elayer)
            if etype == "INSERT":
                _collect_insert(d, e, s)
                continue
            if elayer.upper() != layer:
                continue
            on_layer += 1
            if etype == "LINE":
                a, b = e.dxf.start, e.dxf.end
                if abs(a.z - b.z) > TOL_LEN / s:
                    warnings.append(f"LINE {e.dxf.handle}: not horizontal; skipped")
                    continue
                _add_seg(d, (a.x, a.y), (b.x, b.y), e, a.z, 0.0)
            elif etype == "LWPOLYLINE":
                _collect_lwpolyline(d, e, warnings)
            elif etype == "POLYLINE":
                _collect_polyline(d, e, warnings)
            elif etype in ("TEXT", "MTEXT"):
                _collect_label(d, e, etype)
            elif etype in ("ARC", "CIRCLE", "ELLIPSE", "SPLINE"):
                warnings.append(f"{etype} {e.dxf.handle} on layer {elayer}: curved walls are "
                                "not supported; skipped")
            else:
                ignored[etype] = ignored.get(etype, 0) + 1
        except CadImportError:
            raise
        except Exception as exc:  # noqa: BLE001 - one damaged entity must not sink the drawing
            handle = getattr(getattr(e, "dxf", None), "handle", "?")
            warnings.append(f"entity {handle}: cannot be read ({type(exc).__name__}); skipped")
    if ignored:
        warnings.append(f"entities on layer {wall_layer} that are not walls were ignored: "
                        + ", ".join(f"{n} {t}" for t, n in sorted(ignored.items())))
    if on_layer == 0:
        try:
            declared = {str(x.dxf.name) for x in doc.layers}
        except Exception:  # noqa: BLE001
            declared = set()
        names = sorted(declared | layers_seen)
        if layer in {x.upper() for x in declared}:
            raise CadImportError(
                f"the wall layer {wall_layer!r} is declared but holds no entities "
                f"({n} entities in the model space; is the file truncated?)", code="no_walls")
        raise CadImportError(
            f"the drawing has no entities on the wall layer {wall_layer!r} and no layer is named as a wall layer; "
            "its layers are: "
            + (", ".join(names) if names else "(none)")
            + ". Draw walls on that layer or pass the option wall_layer (CLI: --option wall_layer=NAME)", code="no_wall_layer")
    return d


def _add_seg(d: _Drawing, a, b, e, z: float, width: float) -> None:
    s = d.scale
    a = np.array(a[:2], float) * s
    b = np.array(b[:2], float) * s
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b)) and _finite(z, width)):
        raise ValueError("non-finite coordinates")
    ext = float(e.dxf.get("thickness", 0.0) or 0.0)
    d.segments.append(_Seg(a, b, str(e.dxf.handle), float(z) * s, abs(ext) * s, abs(width) * s,
                           str(e.dxf.get("layer", "0")), _xdata(e)))


def _check_extrusion(e) -> bool:
    ex = e.dxf.get("extrusion", (0.0, 0.0, 1.0))
    return abs(abs(ex[2]) - 1.0) < 1e-9


def _collect_lwpolyline(d: _Drawing, e, warnings: list[str]) -> None:
    from ezdxf.math import OCS

    if not _check_extrusion(e):
        warnings.append(f"LWPOLYLINE {e.dxf.handle}: not in the plan (tilted extrusion); skipped")
        return
    ocs = OCS(e.dxf.get("extrusion", (0, 0, 1)))
    elev = float(e.dxf.get("elevation", 0.0) or 0.0)
    pts = list(e.get_points("xyseb"))
    if len(pts) < 2:
        warnings.append(f"LWPOLYLINE {e.dxf.handle}: fewer than two vertices; skipped")
        return
    const = float(e.dxf.get("const_width", 0.0) or 0.0)
    closed = bool(e.closed)
    n = len(pts) if closed else len(pts) - 1
    for i in range(n):
        p, q = pts[i], pts[(i + 1) % len(pts)]
        if abs(p[4]) > 1e-9:
            warnings.append(f"LWPOLYLINE {e.dxf.handle} segment {i + 1}: an arc (bulge); "
                            "curved walls are not supported; skipped")
            continue
        width = const or (p[2] if abs(p[2] - p[3]) < 1e-9 else 0.0)
        a = ocs.to_wcs((p[0], p[1], elev))
        b = ocs.to_wcs((q[0], q[1], elev))
        _add_seg(d, (a.x, a.y), (b.x, b.y), e, a.z, width)


def _collect_polyline(d: _Drawing, e, warnings: list[str]) -> None:
    if not e.is_2d_polyline:
        warnings.append(f"POLYLINE {e.dxf.handle}: a 3D polyline or mesh; skipped")
        return
    from ezdxf.math import OCS

    ocs = OCS(e.dxf.get("extrusion", (0, 0, 1)))
    verts = list(e.vertices)
    closed = bool(e.is_closed)
    n = len(verts) if closed else len(verts) - 1
    const = float(e.dxf.get("default_start_width", 0.0) or 0.0)
    for i in range(max(n, 0)):
        v, w = verts[i], verts[(i + 1) % len(verts)]
        if abs(float(v.dxf.get("bulge", 0.0) or 0.0)) > 1e-9:
            warnings.append(f"POLYLINE {e.dxf.handle} segment {i + 1}: an arc (bulge); skipped")
            continue
        a = ocs.to_wcs(v.dxf.location)
        b = ocs.to_wcs(w.dxf.location)
        _add_seg(d, (a.x, a.y), (b.x, b.y), e, a.z, const)


def _collect_insert(d: _Drawing, e, s: float) -> None:
    name = str(e.dxf.get("name", "")).upper()
    kind = next((k for prefix, k in OPENING_PREFIXES if name.startswith(prefix)), None)
    if kind is None:
        return
    p = e.dxf.insert
    if not _check_extrusion(e):
        return
    from ezdxf.math import OCS

    w = OCS(e.dxf.get("extrusion", (0, 0, 1))).to_wcs(p)
    pt = np.array([w.x, w.y], float) * s
    if not np.all(np.isfinite(pt)):
        return
    attribs = {str(a.dxf.tag).upper(): str(a.dxf.text) for a in e.attribs}
    d.inserts.append(_Insert(kind, pt, str(e.dxf.handle), attribs))


def _collect_label(d: _Drawing, e, etype: str) -> None:
    if etype == "TEXT":
        _, p, _ = e.get_placement()
        text = str(e.dxf.get("text", ""))
        rot = math.radians(float(e.dxf.get("rotation", 0.0) or 0.0))
    else:
        p = e.dxf.insert
        text = e.plain_text() if hasattr(e, "plain_text") else str(e.text)
        rot = math.radians(float(e.get_rotation()) if hasattr(e, "get_rotation")
                           else float(e.dxf.get("rotation", 0.0) or 0.0))
    text = text.strip()
    if not text or not _finite(p.x, p.y, rot):
        return
    d.labels.append(_Label(text, np.array([p.x, p.y]) * d.scale,
                           np.array([math.cos(rot), math.sin(rot)]), str(e.dxf.handle), _xdata(e)))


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


# ---------------------------------------------------------------- centre-line form

def _centre_form(d: _Drawing, opts: ImportOptions, warnings: list[str], table) -> list[dict]:
    s = d.scale
    walls: list[dict] = []
    geo = []  # (a, u, n, length, thickness)
    used: set[str] = set()
    defaulted_t, defaulted_h = [], []
    per_entity: dict[str, int] = {}
    for seg in d.segments:
        per_entity[seg.handle] = per_entity.get(seg.handle, 0) + 1
    counter: dict[str, int] = {}
    for seg in d.segments:
        length = float(np.hypot(*(seg.b - seg.a)))
        if length < TOL_LEN:
            warnings.append(f"entity {seg.handle}: a zero-length wall line; skipped")
            continue
        xd = seg.xdata
        t = seg.width or _length_value(xd, "thickness", s, warnings, seg.handle)
        if not t:
            t = (opts.layer_thickness or {}).get(seg.layer) or \
                (opts.layer_thickness or {}).get(seg.layer.upper())
            if not t:
                t = opts.thickness
                defaulted_t.append(seg.handle)
        h = _length_value(xd, "height", s, warnings, seg.handle) or seg.extrusion
        if not h:
            h = opts.height
            defaulted_h.append(seg.handle)
        z = _length_value(xd, "base_z", s, warnings, seg.handle)
        z = seg.z if z is None else z
        z = z if z else opts.base_z
        if t <= 0 or h <= 0:
            warnings.append(f"entity {seg.handle}: non-positive thickness or height; skipped")
            continue
        base = xd.get("id") or f"W{len(walls) + 1}"
        if per_entity[seg.handle] > 1 and xd.get("id"):
            counter[seg.handle] = counter.get(seg.handle, 0) + 1
            base = f"{base}-{counter[seg.handle]}"
        wid = unique_id(base, used)
        walls.append(_wall_doc(wid, seg.a, seg.b, z, h, t, _wall_fields(xd, table, s, warnings, seg.handle)))
        walls[-1]["source"] = str(seg.handle)
        u = (seg.b - seg.a) / length
        geo.append((seg.a, u, np.array([-u[1], u[0]]), length, t))
    if defaulted_t:
        warnings.append(f"{len(defaulted_t)} wall(s) without a thickness use the default "
                        f"{opts.thickness} m (entities {', '.join(defaulted_t[:10])})")
    if defaulted_h:
        warnings.append(f"{len(defaulted_h)} wall(s) without a height use the default "
                        f"{opts.height} m (entities {', '.join(defaulted_h[:10])})")
    used_o: set[str] = set()
    if geo:
        ga = np.array([g[0] for g in geo])
        gu = np.array([g[1] for g in geo])
        gn = np.array([g[2] for g in geo])
        glen = np.array([g[3] for g in geo])
        gt = np.array([g[4] for g in geo])
    for ins in d.inserts:
        best = None
        if geo:  # the wall line nearest to the insert point that it lies on
            rel = ins.p - ga
            along = np.einsum("ij,ij->i", rel, gu)
            lat = np.abs(np.einsum("ij,ij->i", rel, gn))
            ok = (along >= -TOL_LEN) & (along <= glen + TOL_LEN) & (lat <= gt / 2 + TOL_LEN)
            if ok.any():
                best = int(np.flatnonzero(ok)[np.argmin(lat[ok])])
        if best is None:
            warnings.append(f"INSERT {ins.handle} ({ins.kind}): not on a wall line; ignored")
            continue
        a, u, n, length, t = geo[best]
        try:
            width = float(ins.attribs.get("WIDTH", "")) * s
        except ValueError:
            warnings.append(f"INSERT {ins.handle}: no numeric WIDTH attribute; skipped")
            continue
        if not (math.isfinite(width) and width > 0):
            warnings.append(f"INSERT {ins.handle}: WIDTH must be positive; skipped")
            continue
        hs = _opening_heights(ins, ins.kind, opts, s, warnings)
        if hs is None:
            continue
        along = float((ins.p - a) @ u)
        offset = along - width / 2
        if offset < -TOL_LEN or offset + width > length + TOL_LEN:
            warnings.append(f"INSERT {ins.handle}: the {ins.kind} reaches beyond the end of wall "
                            f"{walls[best]['id']} (across two walls?); skipped")
            continue
        oid = unique_id(ins.attribs.get("ID") or f"O{sum(len(w['openings']) for w in walls) + 1}",
                        used_o)
        walls[best]["openings"].append({"id": oid, "kind": ins.kind, "offset": r(max(offset, 0.0)),
                                        "width": r(width), "sill": r(hs[0]), "head": r(hs[1])})
    for w in walls:
        w["openings"].sort(key=lambda o: o["offset"])
    return walls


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
