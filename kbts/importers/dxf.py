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

import io
import logging
import math
from pathlib import Path
from typing import Any

import numpy as np

from kbts.importers import ImportResult
from kbts.importers.cad_common import (
    CadImportError,
    ImportOptions,
    check_size,
    material_table,
    plan_document,
    r,
    unique_id,
)
from kbts.importers.dxf_faces import _FaceForm, _guess_form
from kbts.importers.dxf_layers import LINE_TYPES, find_wall_layer
from kbts.importers.dxf_model import (
    APPID,
    INSUNITS,
    OPENING_PREFIXES,
    TOL_LEN,
    UNIT_NAMES,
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
            elif etype == "ARC" and _is_swing(e, s):
                ignored["ARC (door swing)"] = ignored.get("ARC (door swing)", 0) + 1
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


def _is_swing(e, s: float) -> bool:
    """An ARC drawn as a door's swing: a quarter circle (80 to 100 degrees) of a door leaf's
    radius (0.5 to 1.5 m)."""
    try:
        span = (float(e.dxf.end_angle) - float(e.dxf.start_angle)) % 360.0
        radius = float(e.dxf.radius) * s
    except (TypeError, ValueError, AttributeError):
        return False
    return 80.0 <= span <= 100.0 and 0.5 <= radius <= 1.5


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
