"""Plans that do not depend on how the machine's numpy orders equal keys.

numpy's default ``argsort`` (``kind="quicksort"``, an introsort) is SIMD-dispatched: with
AVX-512, AVX2 or the baseline loops it orders equal keys each its own way, so a plan ranked by it
can change with the CPU (the house read 28 or 29 stops on two machines, fixed in
:mod:`kbts.station_elimination`). Every ``argsort`` in the planning packages is therefore stable
(``kind="stable"``: equal keys in index order on every machine)."""
from __future__ import annotations

import ast
from pathlib import Path
from types import SimpleNamespace

import numpy as np

import kbts.importers.junction_rebuild as jr
from tests.other_ties import OtherTies

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("motion", "kbts", "sim", "service")


def _unstable_argsorts(src: str) -> list[int]:
    """Lines of ``argsort`` calls (``np.argsort(...)``, ``a.argsort(...)``) without ``kind="stable"``."""
    out = []
    for node in ast.walk(ast.parse(src)):
        if isinstance(node, ast.Call) and isinstance(node.func, (ast.Attribute, ast.Name)):
            name = node.func.attr if isinstance(node.func, ast.Attribute) else node.func.id
            if name != "argsort":
                continue
            kind = next((k.value for k in node.keywords if k.arg == "kind"), None)
            if not (isinstance(kind, ast.Constant) and kind.value == "stable"):
                out.append(node.lineno)
    return out


def test_the_scan_finds_an_unstable_argsort():
    assert _unstable_argsorts("import numpy as np\nx = np.argsort(a)\ny = a.argsort(kind='stable')\n") == [2]
    assert _unstable_argsorts("z = np.argsort(a, axis=1, kind='quicksort')\n") == [1]
    assert _unstable_argsorts("z = np.argsort(a, kind='stable')\n") == []


def test_every_argsort_in_the_planning_packages_is_stable():
    found = []
    for pkg in PACKAGES:
        for f in sorted((ROOT / pkg).rglob("*.py")):
            found += [f"{f.relative_to(ROOT)}:{ln}" for ln in _unstable_argsorts(f.read_text())]
    assert found == []


def test_the_junction_pairs_do_not_depend_on_how_the_machine_orders_ties(monkeypatch):
    """Leaves that start at the same x (an L's two legs, a T's stem under its top): the near pairs
    come in the same order whatever order the machine's sort gives equal keys."""
    def leaf(x0, y0, x1, y1):
        return SimpleNamespace(start=np.array([x0, y0], float), end=np.array([x1, y1], float), base_z=0.0, height=2.0)

    leaves = [leaf(0, 0, 5, 0), leaf(0, 0, 0, 4), leaf(0, 4, 5, 4), leaf(5, 0, 5, 4), leaf(2.5, 0, 2.5, 4)]
    margin = [0.2] * len(leaves)
    runs = []
    for other in (False, True):
        if other:
            monkeypatch.setattr(jr, "np", OtherTies())
        runs.append(jr.near_pairs(leaves, margin))
    assert runs[0] == runs[1] and len(runs[0]) > 4
