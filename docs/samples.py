#!/usr/bin/env python3
"""Sample outputs in the docs, written by the code itself.

A sample in README.md or docs/*.md is an HTML comment naming a command, followed by a fenced
block with what that command prints::

    <!-- sample: wallbuilder plan data/walls/garden-wall.json -o layout.json -->
    ```
    garden wall: 1 walls, 246 bricks, ...
    ```

After ``sample:`` comes the command line, then optional ``; keep: REGEX`` (only the lines
that match are shown) and ``; approx: REGEX`` (matching lines hold figures of a simulation
that differ a little from CPU to CPU: their whole numbers may differ by 2 %, like the decimals
everywhere, and their decimals by :data:`APPROX_REL_TOL` or :data:`APPROX_ABS_TOL`). Rich's tables are shown compact: no borders, no titles.

``python docs/samples.py`` (``make docs``) runs every sample and rewrites its block;
``tests/test_docs.py`` runs them again and fails when a block no longer says what the code
prints (see :func:`difference`), so figures in the docs cannot drift. Timings (``in 14 ms``,
wall time, realtime factor) are compared as text only.

Commands run in a scratch folder that sees the repository's ``data/``, with a fixed terminal
width; their files are thrown away.
"""
from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOC_FILES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
COLUMNS = 110
#: relative tolerance of decimals (and of whole numbers on ``approx`` lines)
REL_TOL = 0.02
#: relative tolerance of decimals on ``approx`` lines (sub-millimetre errors of a noisy simulation)
APPROX_REL_TOL = 0.10
#: absolute tolerance of decimals on ``approx`` lines, beside the relative one: a seeded
#: simulation's sub-millimetre errors move by some hundredths of a millimetre from CPU to CPU
#: (last bits of BLAS kernels and vector maths, carried on by the servo loop and the contacts):
#: the garden sample's placement error max read 0.363 mm on the machine that wrote it, 0.423 mm
#: on the next one (AVX2, no AVX-512), 0.411 mm there with OPENBLAS_CORETYPE=Sandybridge
APPROX_ABS_TOL = 0.1
#: lines whose numbers are timings of this machine: compared as text only
VOLATILE_LINES = re.compile(r"\bin [\d.,]+ ?(ms|s|min)\b|wall time|realtime factor|planning time|\bRSS\b")

SAMPLE_RE = re.compile(r"<!-- sample: (?P<spec>.+?) -->\n```[a-z]*\n(?P<body>.*?)```", re.S)
NUMBER_RE = re.compile(r"[-+]?\d[\d,]*(?:\.\d+)?(?:[eE][-+]?\d+)?")
BOX_BORDER = re.compile(r"^[\s\u2500-\u257f]*$")  # a line of box drawing only: a border


@dataclass(frozen=True)
class Sample:
    """One sample: the command, its filters, and where it stands."""

    argv: tuple[str, ...]
    keep: re.Pattern | None
    approx: re.Pattern | None
    doc: Path
    body: str

    @property
    def name(self) -> str:
        return f"{self.doc.name}: {' '.join(self.argv)}"


def parse_spec(spec: str) -> tuple[tuple[str, ...], re.Pattern | None, re.Pattern | None]:
    parts = [p.strip() for p in spec.split("; ")]
    argv = tuple(shlex.split(parts[0]))
    opts = dict(p.split(": ", 1) for p in parts[1:])
    unknown = set(opts) - {"keep", "approx"}
    if unknown:
        raise ValueError(f"sample {parts[0]!r}: unknown option(s) {sorted(unknown)}")
    return argv, *(re.compile(opts[k]) if k in opts else None for k in ("keep", "approx"))


def samples(docs: list[Path] | None = None) -> list[Sample]:
    out = []
    for doc in docs or DOC_FILES:
        for m in SAMPLE_RE.finditer(doc.read_text(encoding="utf-8")):
            argv, keep, approx = parse_spec(m.group("spec"))
            if argv[:1] != ("wallbuilder",):
                raise ValueError(f"{doc.name}: a sample runs `wallbuilder ...`, not {argv[0]!r}")
            out.append(Sample(argv, keep, approx, doc, m.group("body")))
    return out


def compact(text: str) -> str:
    """Rich's tables without borders and titles: a row per line, cells between ``│``."""
    lines = []
    for line in text.splitlines():
        if BOX_BORDER.match(line):
            continue
        if line.startswith(" ") and "│" not in line and "┃" not in line:
            continue  # a table title (rich centres it over the table)
        lines.append(line.replace("┃", "│").rstrip())
    return "\n".join(lines) + "\n"


def run(sample: Sample, timeout: float = 600) -> str:
    """What the sample's command prints now, filtered as the sample says."""
    exe = Path(sys.executable).with_name("wallbuilder")
    cmd = [str(exe) if exe.exists() else "wallbuilder", *sample.argv[1:]]
    env = {**os.environ, "COLUMNS": str(COLUMNS), "NO_COLOR": "1", "TERM": "dumb"}
    env.pop("DATABASE_URL", None)
    with tempfile.TemporaryDirectory(prefix="wallbuilder-sample-") as tmp:
        (Path(tmp) / "data").symlink_to(ROOT / "data")
        proc = subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(f"{sample.name} exited {proc.returncode}:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    text = compact(proc.stdout + proc.stderr)
    if sample.keep is not None:
        text = "".join(line + "\n" for line in text.splitlines() if sample.keep.search(line))
    return text


def _number(tok: str) -> float:
    return float(tok.replace(",", ""))


def difference(expected: str, actual: str, approx: re.Pattern | None = None) -> str | None:
    """``None`` when ``actual`` says what ``expected`` says, else the first difference.

    Line by line: the words must match (white space folded); whole numbers exactly (except
    on ``approx`` lines), decimals within :data:`REL_TOL` (on ``approx`` lines within
    :data:`APPROX_REL_TOL` or :data:`APPROX_ABS_TOL`, whichever is wider); lines naming a timing
    (:data:`VOLATILE_LINES`) compare their words only."""
    e_lines, a_lines = expected.strip().splitlines(), actual.strip().splitlines()
    if len(e_lines) != len(a_lines):
        return f"{len(e_lines)} lines in the docs, {len(a_lines)} printed now:\n{actual}"
    for e, a in zip(e_lines, a_lines):
        e_words, a_words = (" ".join(NUMBER_RE.sub("#", x).split()) for x in (e, a))
        if e_words != a_words:
            return f"docs say {e.strip()!r}, the code prints {a.strip()!r}"
        if VOLATILE_LINES.search(e):
            continue
        loose = approx is not None and approx.search(e) is not None
        for x, y in zip(NUMBER_RE.findall(e), NUMBER_RE.findall(a)):
            vx, vy = _number(x), _number(y)
            decimal = "." in x or "e" in x.lower()
            exact = not loose and not decimal
            tol = APPROX_REL_TOL if loose and decimal else REL_TOL
            slack = APPROX_ABS_TOL if loose and decimal else 0.0
            if (vx != vy) if exact else abs(vx - vy) > max(tol * max(abs(vx), abs(vy), 1e-9), slack):
                return f"docs say {x} in {e.strip()!r}, the code prints {y}: {a.strip()!r}"
    return None


def rewrite(docs: list[Path] | None = None) -> list[str]:
    """Run every sample and write what it prints into its block; the names of changed docs."""
    changed = []
    for doc in docs or DOC_FILES:
        text = doc.read_text(encoding="utf-8")

        def fill(m: re.Match) -> str:
            argv, keep, approx = parse_spec(m.group("spec"))
            out = run(Sample(argv, keep, approx, doc, m.group("body")))
            return f"<!-- sample: {m.group('spec')} -->\n```\n{out}```"

        new = SAMPLE_RE.sub(fill, text)
        if new != text:
            doc.write_text(new, encoding="utf-8")
            changed.append(str(doc.relative_to(ROOT)))
    return changed


if __name__ == "__main__":
    for name in rewrite():
        print(f"rewrote {name}")
