"""Keep the user docs honest: what README.md and docs/ name must exist.

- every ``wallbuilder <command> [<subcommand>]`` they name answers ``--help`` with exit 0
  (typer's CliRunner on :data:`service.cli.app`);
- every repository path they name (``data/...``, ``docs/...``, ``service/...``, globs too)
  exists;
- every example plan in ``data/walls`` and site in ``data/sites`` is described in that
  folder's README.md;
- every field of the plan's JSON Schema appears in docs/plan-format.md, and every ``/v1``
  route of the OpenAPI document in docs/api.md.

Nothing here runs a plan or a server; the whole module takes a few seconds.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", ROOT / "docs" / "plan-format.md", ROOT / "docs" / "api.md",
        ROOT / "docs" / "architecture.md"]

# `wallbuilder plan`, `.venv/bin/wallbuilder keys create`; not `wallbuilder/plan@1` or `Wallbuilder`
COMMAND_RE = re.compile(r"(?<![\w.-])wallbuilder[ \t\n]+([a-z][a-z-]*)(?:[ \t\n]+([a-z][a-z-]*))?")
# repository paths: a top-level folder of the repo, then path characters (globs allowed)
PATH_RE = re.compile(r"(?<![\w./@-])((?:data|docs|tests|benchmarks|service|kbts|motion|sim|console|\.ci)/"
                     r"(?:[\w./*=@-]*[\w*/])?)")
ROOT_FILES = ("Makefile", "pyproject.toml")


def _text(path: Path) -> str:
    return path.read_text(encoding="utf-8")


def _commands() -> list[tuple[str, ...]]:
    """Each distinct command line prefix the docs name: ("plan",) or ("keys", "create")."""
    from service.cli import app

    root = typer.main.get_command(app)  # the root group: .commands maps names to commands
    seen: dict[tuple[str, ...], None] = {}
    for doc in DOCS:
        for first, second in COMMAND_RE.findall(_text(doc)):
            sub = root.commands.get(first)
            # a command group (typer ships its own click: test by the attribute, not the class)
            if second and isinstance(getattr(sub, "commands", None), dict):
                seen[(first, second)] = None
            else:
                seen[(first,)] = None
    return list(seen)


def test_docs_name_commands() -> None:
    """The scan finds the tour's commands (guards the regex itself)."""
    cmds = _commands()
    for expected in [("plan",), ("simulate",), ("batch",), ("serve",), ("worker",), ("schema",),
                     ("db", "upgrade"), ("keys", "create"), ("keys", "dev"), ("materials", "load")]:
        assert expected in cmds, f"README/docs no longer mention `wallbuilder {' '.join(expected)}`"


@pytest.mark.parametrize("words", _commands(), ids=lambda w: " ".join(w))
def test_documented_command_exists(words: tuple[str, ...]) -> None:
    from service.cli import app

    result = CliRunner().invoke(app, [*words, "--help"])
    assert result.exit_code == 0, f"`wallbuilder {' '.join(words)} --help` exited {result.exit_code}:\n{result.output}"


def _paths() -> list[tuple[str, str]]:
    out: dict[tuple[str, str], None] = {}
    for doc in DOCS:
        text = _text(doc)
        for p in PATH_RE.findall(text):
            out[(doc.name, p)] = None
        for name in ROOT_FILES:
            if re.search(rf"`{re.escape(name)}`", text):
                out[(doc.name, name)] = None
    return list(out)


def test_docs_name_paths() -> None:
    names = {p for _, p in _paths()}
    assert "data/walls/garden-wall.json" in names and "docs/cad.md" in names


@pytest.mark.parametrize("doc,path", _paths(), ids=lambda v: v)
def test_documented_path_exists(doc: str, path: str) -> None:
    if any(ch in path for ch in "*?["):
        assert list(ROOT.glob(path)), f"{doc}: {path} matches no file"
    else:
        assert (ROOT / path).exists(), f"{doc} names {path}, which is not in the repository"


@pytest.mark.parametrize("folder,pattern", [("data/walls", "*.json"), ("data/sites", "*.json"),
                                            ("data/sites", "plans/*.json")])
def test_every_example_is_described(folder: str, pattern: str) -> None:
    readme = _text(ROOT / folder / "README.md")
    files = sorted((ROOT / folder).glob(pattern))
    assert files, f"no {pattern} in {folder}"
    for f in files:
        rel = f.relative_to(ROOT / folder).as_posix()
        assert f"`{rel}`" in readme, f"{folder}/README.md does not describe {rel}"


def test_plan_format_lists_every_schema_field() -> None:
    from kbts.spec import plan_json_schema

    schema = plan_json_schema()
    doc = _text(ROOT / "docs" / "plan-format.md")
    fields = set(schema["properties"])
    for model in schema.get("$defs", {}).values():
        fields |= set(model.get("properties", {}))
    missing = sorted(f for f in fields if f"`{f}`" not in doc)
    assert not missing, f"docs/plan-format.md does not describe {missing}"


def test_api_doc_lists_every_route() -> None:
    from service.app import create_app

    paths = create_app(start_engine=False).openapi()["paths"]
    doc = _text(ROOT / "docs" / "api.md")
    missing = []
    for path, ops in paths.items():
        if not path.startswith("/v1"):
            continue
        # docs write /v1/plans/{id}; OpenAPI names the id parameter ({plan_id}, {item_id})
        generic = re.sub(r"\{\w*_id\}", "{id}", path)
        for method in ops:
            if method.upper() not in ("GET", "POST", "PUT", "DELETE", "PATCH"):
                continue
            pattern = re.compile(rf"`{method.upper()} {re.escape(generic)}(\?[^`]*)?`")
            if not pattern.search(doc):
                missing.append(f"{method.upper()} {generic}")
    assert not missing, f"docs/api.md does not list {missing}"


def _doc_script(name: str):
    """A script of docs/ loaded as a module (docs/ is not a package)."""
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location(f"doc_{name}", ROOT / "docs" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # dataclasses look their module up there
    spec.loader.exec_module(mod)
    return mod


SAMPLES = _doc_script("samples")
MODULES = _doc_script("modules")


def test_module_index_is_current() -> None:
    """docs/modules.md lists every module with its docstring's first sentence (run
    ``.venv/bin/python docs/modules.py`` to rewrite it)."""
    assert MODULES.TARGET.read_text(encoding="utf-8") == MODULES.render(), \
        "docs/modules.md is not current: run .venv/bin/python docs/modules.py"


def test_module_index_names_every_module() -> None:
    listed = set(re.findall(r"^\| `([\w/]+\.py)` \|", MODULES.render(), re.M))
    found = {p.as_posix() for d in ("motion", "kbts", "sim", "service") for p in
             (q.relative_to(ROOT) for q in (ROOT / d).rglob("*.py")) if "migrations" not in p.parts}
    assert found and found == listed
    assert all(MODULES.summary(Path(p)) for p in found), "a module without a docstring"


def test_sample_comparison_tells_drift_from_noise() -> None:
    diff = SAMPLES.difference
    assert diff("site: 6 stations, driving 35.0 m", "site: 6 stations, driving 35.2 m") is None
    assert diff("site: 7 stations, driving 35.0 m", "site: 6 stations, driving 35.0 m")
    assert diff("site: 6 stations, driving 37.4 m", "site: 6 stations, driving 35.0 m")
    assert diff("laid out in 43 ms", "laid out in 14 ms") is None
    error = re.compile("error")
    assert diff("│ placement error [mm] │ 0.501 │", "│ placement error [mm] │ 0.487 │") is not None
    assert diff("│ placement error [mm] │ 0.501 │", "│ placement error [mm] │ 0.487 │", error) is None
    assert diff("│ placement error [mm] │ 0.363 │", "│ placement error [mm] │ 0.423 │", error) is None  # two CPUs
    assert diff("│ placement error [mm] │ 0.501 │", "│ placement error [mm] │ 0.651 │", error) is not None
    assert diff("│ placement error [mm] │ 3.63 │", "│ placement error [mm] │ 3.90 │", error) is None  # 10 %
    assert diff("│ placement error [mm] │ 3.63 │", "│ placement error [mm] │ 4.10 │", error) is not None
    assert diff("│ bricks placed │ 6 │", "│ bricks placed │ 5 │", error) is not None
    assert diff("│ bricks │ 246 │", "│ bricks │ 246 │ 3 │")
    assert diff("one line", "one line\ntwo lines")
    assert SAMPLES.compact("title\n┏━┳━┓\n┃ a ┃ b ┃\n┡━╇━┩\n│ 1 │ 2 │\n└─┴─┘\n") == "title\n│ a │ b │\n│ 1 │ 2 │\n"


def test_docs_have_samples() -> None:
    names = [" ".join(s.argv) for s in SAMPLES.samples()]
    assert any(n.startswith("wallbuilder plan data/walls/garden-wall.json") for n in names)
    assert any("--site" in n for n in names) and any(n.startswith("wallbuilder simulate") for n in names)


@pytest.mark.slow
@pytest.mark.parametrize("sample", SAMPLES.samples(), ids=lambda s: " ".join(s.argv[1:4]))
def test_sample_output_is_current(sample) -> None:
    """Each sample block in the docs says what its command prints today (run
    ``.venv/bin/python docs/samples.py`` to rewrite them)."""
    why = SAMPLES.difference(sample.body, SAMPLES.run(sample), sample.approx)
    assert why is None, f"{sample.name}: {why}\nrun .venv/bin/python docs/samples.py"

