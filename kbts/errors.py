"""Errors of the KBTS layer (plans, importers, catalogue, layout, rules).

All derive from :class:`motion.errors.WallbuilderError`: each has a stable ``code``, a human
``message`` and, for errors about a field of a plan document, ``path``: the JSON path of that
field (``walls[2].openings[0].width``). The CLI prints ``path: message`` and exits with 2; the
API returns ``{"code", "message", "path"}`` with a 4xx status.
"""
from __future__ import annotations

from motion.errors import WallbuilderError


class KbtsError(WallbuilderError):
    """Base of every expected error raised by ``kbts``."""

    code = "kbts_error"


class PlanError(KbtsError):
    """A wall plan that is malformed or inconsistent; ``path`` names the offending field."""

    code = "plan_error"


class ImportError_(PlanError):
    """A plan file that cannot be read (unknown format, not JSON, broken DXF/IFC).

    Named with a trailing underscore so it does not shadow the builtin ``ImportError``.
    """

    code = "import_error"


class CatalogError(KbtsError):
    """An unknown or inconsistent catalogue entry (brick, mortar, pallet, lintel, rule)."""

    code = "catalog_error"


class RuleError(CatalogError):
    """Technology rules that are missing, conflicting or malformed."""

    code = "rule_error"


class LayoutError(KbtsError):
    """A plan that is valid but cannot be laid out (raised by the layout engine)."""

    code = "layout_error"
