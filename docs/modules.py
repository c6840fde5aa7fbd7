#!/usr/bin/env python3
"""The module index ``docs/modules.md``, written from the modules' own docstrings.

Every module of the four packages (``motion``, ``kbts``, ``sim``, ``service``; Alembic's
migration scripts left out) gets a row: its path and the first paragraph of its docstring, cut
at the first sentence. ``python docs/modules.py`` (``make docs``) rewrites the file;
``tests/test_docs.py`` fails when the file is not what this script writes, so the index
cannot miss a module or drift from what the modules say they hold.
"""
from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET = ROOT / "docs" / "modules.md"
PACKAGES = ("motion", "kbts", "sim", "service")
LAYERS = {"motion": 1, "kbts": 2, "sim": 3, "service": 4}
MAX_CHARS = 220

HEADER = """# Module index

One row per module, bottom layer first (see `architecture.md` for the layers and how they work
together). Each row is the first sentence of the module's own docstring: written by
`python docs/modules.py` (`make docs`), checked by `tests/test_docs.py`.
"""


def modules() -> list[Path]:
    """Every module of the packages, relative to the repository, in layer then path order."""
    out = []
    for pkg in PACKAGES:
        for f in sorted((ROOT / pkg).rglob("*.py")):
            rel = f.relative_to(ROOT)
            if "migrations" in rel.parts:
                continue
            out.append(rel)
    return out


def summary(path: Path) -> str:
    """The first sentence of the module's docstring, on one line, Markdown-safe in a table."""
    doc = ast.get_docstring(ast.parse((ROOT / path).read_text(encoding="utf-8"))) or ""
    para = " ".join(doc.strip().split("\n\n", 1)[0].split())
    m = re.search(r"(?<![a-z]\.[a-z])(?<!e\.g)(?<!i\.e)(?<!\bvs)\.(\s|$)", para)
    text = para[: m.start() + 1] if m else para
    if len(text) > MAX_CHARS:
        text = text[: MAX_CHARS - 3].rsplit(" ", 1)[0] + " ..."
    return text.replace("|", "\\|")


def render() -> str:
    """The whole of ``docs/modules.md``."""
    parts = [HEADER]
    by_pkg: dict[str, list[Path]] = {}
    for p in modules():
        by_pkg.setdefault(p.parts[0], []).append(p)
    for pkg in PACKAGES:
        parts.append(f"\n## {LAYERS[pkg]}. `{pkg}/`\n\n| module | what it holds |\n|---|---|\n")
        for p in by_pkg.get(pkg, []):
            parts.append(f"| `{p.as_posix()}` | {summary(p)} |\n")
    return "".join(parts)


def main() -> int:
    TARGET.write_text(render(), encoding="utf-8")
    print(f"{TARGET.relative_to(ROOT)}: {len(modules())} modules")
    return 0


if __name__ == "__main__":
    sys.exit(main())
