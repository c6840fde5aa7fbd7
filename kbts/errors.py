"""Errors of the KBTS layer (plans, importers, catalogue, layout, rules).

All derive from :class:`motion.errors.WallbuilderError`: each has a stable ``code``, a human
``message`` and, for errors about a field of a plan document, ``path``: the JSON path of that
field (``walls[2].openings[0].width``). The CLI prints ``path: message`` and exits with 2; the
API returns ``{"code", "message", "path"}`` with a 4xx status.
"""
from __future__ import annotations

import difflib
from typing import Iterable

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


def did_you_mean(name: str, choices: Iterable[str]) -> str:
    """``" (did you mean 'm4'?)"`` or, with no close match, the list of known ids."""
    choices = sorted(choices)
    close = difflib.get_close_matches(name, choices, n=3, cutoff=0.5)
    if not close:
        # ids like "uk-215x102.5x65" vs "uk-215": try a case-insensitive prefix match too
        close = [c for c in choices if c.lower().startswith(name.lower()) or name.lower().startswith(c.lower())][:3]
    if close:
        return " (did you mean " + " or ".join(repr(c) for c in close) + "?)"
    return " (known: " + ", ".join(choices) + ")" if choices else " (the catalogue is empty)"
