"""DESIGN.md's layering: motion -> kbts -> sim -> service, each importing only downward."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAYERS = ["motion", "kbts", "sim", "service"]
FORBIDDEN_BELOW_SERVICE = {"fastapi", "starlette", "uvicorn", "celery", "httpx"}
FORBIDDEN_IN_MOTION = {"mujoco", "sqlalchemy", "pydantic"}


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def _modules(package: str) -> list[Path]:
    return sorted((ROOT / package).rglob("*.py"))


@pytest.mark.parametrize("package", LAYERS)
def test_package_imports_only_downward(package: str) -> None:
    above = set(LAYERS[LAYERS.index(package) + 1:])
    offenders = []
    for path in _modules(package):
        bad = _imports(path) & above
        if package != "service":
            bad |= _imports(path) & FORBIDDEN_BELOW_SERVICE
        if package == "motion":
            bad |= _imports(path) & FORBIDDEN_IN_MOTION
        if bad:
            offenders.append(f"{path.relative_to(ROOT)} imports {sorted(bad)}")
    assert not offenders, "layering broken:\n" + "\n".join(offenders)


def _package_imports(path: Path, package: str) -> set[str]:
    """Modules of ``package`` (dotted, e.g. ``kbts.catalog.types``) that ``path`` imports
    anywhere in its body, function-level imports included."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.startswith(package + "."))
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module \
                and (node.module == package or node.module.startswith(package + ".")):
            out.add(node.module)
            # ``from kbts import bond``: the names may be modules of the package
            out.update(f"{node.module}.{a.name}" for a in node.names)
    return out


@pytest.mark.parametrize("package", ["kbts.catalog", "kbts"])
def test_no_import_circles_inside(package: str) -> None:
    """Inside a package the modules import one way (a deferred import is still a circle)."""
    folder = ROOT.joinpath(*package.split("."))
    mods = {f"{package}.{p.stem}": p for p in folder.glob("*.py") if p.stem != "__init__"}
    graph = {m: {d for d in _package_imports(p, package) if d in mods and d != m} for m, p in mods.items()}
    state: dict[str, int] = {}

    def visit(m: str, trail: list[str]) -> None:
        state[m] = 1
        for d in sorted(graph[m]):
            if state.get(d) == 1:
                raise AssertionError("import circle: " + " -> ".join(trail[trail.index(d):] + [d]))
            if d not in state:
                visit(d, trail + [d])
        state[m] = 2

    for m in sorted(mods):
        if m not in state:
            visit(m, [m])
