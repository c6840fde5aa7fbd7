"""A wall's build-up from its IFC material association (``ifcopenshell.util.element.get_material``).

:func:`build_up` returns the layers across the wall, each with its material names (name,
category, the set's name) and where it lies across the wall: for an
``IfcMaterialLayerSetUsage`` from ``OffsetFromReferenceLine`` and ``DirectionSense`` along the
wall's local y; for a layer set without usage, from the body's face at local y min. A single
material, a constituent set or a material list gives layers without thicknesses
(``thickness`` None): the caller decides which one fills the body. Lengths [m].
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Optional

from kbts.importers.ifc_parse import _BROKEN


@dataclass(frozen=True)
class Layer:
    """One layer: ``names`` to classify (material name, category, set name); ``y0``..``y1`` its
    extent along the wall's local y [m] (None when the association gives no thicknesses)."""

    names: tuple[str, ...]
    thickness: Optional[float] = None
    y0: Optional[float] = None
    y1: Optional[float] = None

    @property
    def label(self) -> str:
        return self.names[0] if self.names else "(unnamed)"


def _names(material, *extra) -> tuple[str, ...]:
    out = []
    if material is not None:
        for attr in ("Name", "Category"):
            v = getattr(material, attr, None)
            if isinstance(v, str) and v.strip():
                out.append(v.strip())
    out += [e for e in extra if isinstance(e, str) and e.strip()]
    return tuple(out)


def build_up(el, scale: float) -> tuple[list[Layer], str]:
    """(layers, kind) of element ``el``; kind is "layers" (with positions), "list" (materials
    without thicknesses) or "none". ``scale``: metres per file length unit."""
    import ifcopenshell.util.element

    try:
        mat = ifcopenshell.util.element.get_material(el)
    except _BROKEN:
        mat = None
    if mat is None:
        return [], "none"
    usage = None
    if mat.is_a("IfcMaterialLayerSetUsage"):
        usage, mat = mat, mat.ForLayerSet
    if mat is None:
        return [], "none"
    if mat.is_a("IfcMaterialLayerSet"):
        set_name = getattr(mat, "LayerSetName", None)
        layers = []
        if usage is not None:
            sense = -1.0 if str(usage.DirectionSense).upper() == "NEGATIVE" else 1.0
            y = float(usage.OffsetFromReferenceLine or 0.0) * scale
        else:
            sense, y = 1.0, None
        pos = 0.0
        for lay in mat.MaterialLayers or []:
            t = float(lay.LayerThickness or 0.0) * scale
            names = _names(lay.Material, getattr(lay, "Name", None), getattr(lay, "Category", None), set_name)
            if t > 0:
                if y is not None:
                    a, b = y + sense * pos, y + sense * (pos + t)
                    layers.append(Layer(names, t, min(a, b), max(a, b)))
                else:
                    layers.append(Layer(names, t, pos, pos + t))  # relative to the body's y-min face
            pos += t
        return layers, ("layers" if usage is not None else "layers-unplaced")
    if mat.is_a("IfcMaterial"):
        return [Layer(_names(mat))], "list"
    if mat.is_a("IfcMaterialConstituentSet"):
        return [Layer(_names(c.Material, getattr(c, "Name", None), getattr(c, "Category", None)))
                for c in (mat.MaterialConstituents or []) if c.Material is not None], "list"
    if mat.is_a("IfcMaterialList"):
        return [Layer(_names(m)) for m in (mat.Materials or [])], "list"
    if mat.is_a("IfcMaterialProfileSet") or mat.is_a("IfcMaterialProfileSetUsage"):
        ps = mat.ForProfileSet if mat.is_a("IfcMaterialProfileSetUsage") else mat
        return [Layer(_names(p.Material)) for p in (ps.MaterialProfiles or []) if p.Material is not None], "list"
    return [], "none"


#: layer abbreviations of Revit-style wall type names ("Wall-Ext_102Bwk-75Ins-100LBlk-12P":
#: thickness in mm, then what the layer is), lower case -> a material name to classify
NAME_ABBREVIATIONS = {
    "bwk": "brickwork", "brk": "brick", "b": "brick", "blk": "concrete block", "lblk": "concrete block",
    "dblk": "concrete block", "cmu": "concrete block", "ins": "insulation", "cav": "air cavity",
    "air": "air space", "p": "plaster", "pl": "plaster", "pb": "plasterboard", "gyp": "gypsum board",
    "std": "stud", "mstd": "metal stud", "tstd": "timber stud", "conc": "concrete", "c": "concrete",
}
_TOKEN = re.compile(r"(\d+(?:\.\d+)?)\s*([A-Za-z]+)")


def layers_from_name(name: str | None) -> list[tuple[str, float]]:
    """(material, thickness [m]) per layer of a Revit-style type name, exterior first, or []
    when a token is not a known layer abbreviation (thicknesses in mm)."""
    if not name:
        return []
    part = name.split(":")[-2] if name.count(":") >= 2 else name.split(":")[-1]
    tokens = _TOKEN.findall(part.split("_", 1)[1] if "_" in part else part)
    out = []
    for num, abbr in tokens:
        mat = NAME_ABBREVIATIONS.get(abbr.lower())
        if mat is None:
            return []
        out.append((mat, float(num) * 1e-3))
    return out if len(out) >= 2 else []


__all__ = ["Layer", "NAME_ABBREVIATIONS", "build_up", "layers_from_name"]
