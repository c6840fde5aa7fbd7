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
