"""Which DXF layer holds the walls, when the user does not say (issue 14 §7).

Drawings by people put walls on a layer named in their office's or country's convention
(``WALLS``, ``A-WALL``, ``A-WALL-EXT``, ``Wand``, ``Wände``, ``mur``, ``muro``, ``pared``,
``muur``, ``vegg``, ...), or on layer ``0``. :func:`find_wall_layer` picks, among the layers
holding line work (lines and polylines):

1. ``WALLS`` (the project's own convention);
2. else the layer whose name matches :data:`WALL_LAYER_PATTERNS` with the most line work;
3. else the only layer with line work (``Defpoints`` never counts).

It returns the layer and a sentence for the warnings, or None when none can be told.
"""
from __future__ import annotations

import fnmatch

#: shell patterns (case-insensitive) of wall layer names in common CAD conventions
WALL_LAYER_PATTERNS = (
    "walls", "wall", "wall-*", "wall_*", "*-wall", "*-wall-*", "*_wall", "*_wall_*", "a-wall*", "a_wall*",
    "*walls*", "wand", "wand-*", "wand_*", "*-wand*", "*wände*", "*waende*", "*mauerwerk*", "mauer*",
    "mur", "murs", "mur-*", "mur_*", "*-mur", "*_mur", "muro", "muros", "*muro*", "pared*", "*-pared*",
    "parete*", "muur*", "*muren*", "vegg*", "*vägg*", "vagg*", "sciana*", "ściana*",
)
LINE_TYPES = ("LINE", "LWPOLYLINE", "POLYLINE")


def is_wall_layer_name(name: str) -> bool:
    low = name.strip().lower()
    return any(fnmatch.fnmatchcase(low, p) for p in WALL_LAYER_PATTERNS)


def find_wall_layer(line_counts: dict[str, int]) -> tuple[str, str] | None:
    """(layer, what was decided) from the line-work count per layer name, or None."""
    counts = {k: v for k, v in line_counts.items() if v > 0 and k.upper() != "DEFPOINTS"}
    for k in counts:
        if k.upper() == "WALLS":
            return k, ""
    named = sorted((k for k in counts if is_wall_layer_name(k)), key=lambda k: (-counts[k], k))
    if named:
        return named[0], (f"walls read from layer {named[0]!r} (its name is a wall layer's; "
                          f"pass the option wall_layer to choose another)")
    if len(counts) == 1:
        (only,) = counts
        return only, (f"no layer is named as a wall layer: walls read from {only!r}, the only layer with "
                      "line work (pass the option wall_layer to choose another)")
    return None


__all__ = ["WALL_LAYER_PATTERNS", "find_wall_layer", "is_wall_layer_name"]
