"""Parse untrusted CAD files in a child process with a wall-time, CPU-time and memory limit.

``parse_in_sandbox(data, filename)`` runs ``python -m service.sandbox`` with the file on
stdin; the child sets ``RLIMIT_AS`` (address space) and ``RLIMIT_CPU`` before importing the
parsers, calls ``kbts.importers.read_plan_bytes`` and writes one JSON object to stdout:
``{"ok": true, "plan", "warnings", "source_format"}`` or ``{"ok": false, "error": {...}}``.
A parser that hangs, explodes in memory or crashes costs the child, never the service.
With ``catalog`` (the service's own materials), its entries go first on stdin as one JSON
line (:mod:`kbts.importers.catalog_json`) and the importer chooses masonry from them.
"""
from __future__ import annotations

import json
import logging
import os
import resource
import signal
import subprocess
import sys
from dataclasses import dataclass, field

from service.errors import SandboxError

log = logging.getLogger(__name__)

DEFAULT_TARGET = "kbts.importers:read_plan_bytes"


@dataclass(frozen=True)
class SandboxResult:
    plan: dict
    warnings: list[str] = field(default_factory=list)
    source_format: str = ""


def _limits(memory_bytes: int, cpu_s: float):
    def apply() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        cpu = max(1, int(cpu_s + 0.999))
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        os.setsid()

    return apply


def parse_in_sandbox(
    data: bytes,
    filename: str,
    *,
    timeout_s: float = 60.0,
    memory_bytes: int = 2 * 1024**3,
    target: str = DEFAULT_TARGET,
    options: dict | None = None,
    catalog=None,
) -> SandboxResult:
    """Run ``target(data, filename)`` (default ``kbts.importers.read_plan_bytes``) in a limited child.

    Raises ``SandboxError`` (``parse_timeout``, ``parse_memory``, ``parse_crashed``) or the
    importer's own error (re-created as a ``SandboxError`` with its code, message and path).
    """
    cmd = [sys.executable, "-m", "service.sandbox", target, filename, json.dumps(options or {})]
    if catalog is not None:  # the service's catalogue, one JSON line before the file's bytes
        from kbts.importers.catalog_json import catalog_to_json

        cmd.append("catalog")
        data = json.dumps(catalog_to_json(catalog), separators=(",", ":")).encode() + b"\n" + bytes(data)
    try:
        proc = subprocess.run(cmd, input=data, capture_output=True, timeout=timeout_s,
                              preexec_fn=_limits(memory_bytes, timeout_s), env={**os.environ, "PYTHONUNBUFFERED": "1"})
    except subprocess.TimeoutExpired:
        raise SandboxError(f"parsing {filename!r} took longer than {timeout_s:g} s", code="parse_timeout",
                           path="file") from None
    out = proc.stdout.decode("utf-8", "replace").strip().splitlines()
    reply = None
    if out:
        try:
            reply = json.loads(out[-1])
        except json.JSONDecodeError:
            reply = None
    if reply is None:
        err = proc.stderr.decode("utf-8", "replace")
        if "MemoryError" in err or "bad_alloc" in err:
            raise SandboxError(f"parsing {filename!r} needed more than {memory_bytes // 2**20} MiB of memory",
                               code="parse_memory", path="file")
        if proc.returncode in (-signal.SIGXCPU, -signal.SIGKILL):
            raise SandboxError(f"parsing {filename!r} used more than {timeout_s:g} s of CPU time",
                               code="parse_timeout", path="file")
        log.warning("sandbox child for %s exited %s: %s", filename, proc.returncode, err[-2000:])
        raise SandboxError(f"the parser for {filename!r} crashed (exit status {proc.returncode})",
                           code="parse_crashed", path="file")
    if not reply.get("ok"):
        e = reply.get("error") or {}
        raise SandboxError(e.get("message", "parse failed"), code=e.get("code", "parse_failed"), path=e.get("path"))
    return SandboxResult(plan=reply["plan"], warnings=list(reply.get("warnings", [])),
                         source_format=reply.get("source_format", ""))


def _child(target: str, filename: str, options_json: str = "{}", catalog: str = "") -> int:
    """The child's side: read stdin (the catalogue's JSON line first when ``catalog``), parse
    (with the importer options), print one JSON line."""
    import importlib

    stdin = sys.stdin.buffer
    cat_line = stdin.readline() if catalog == "catalog" else None
    data = stdin.read()
    mod_name, func_name = target.split(":")
    try:
        options = json.loads(options_json)
        if cat_line is not None:
            from kbts.importers.catalog_json import catalog_from_json

            options["catalog"] = catalog_from_json(json.loads(cat_line))
        func = getattr(importlib.import_module(mod_name), func_name)
        res = func(data, filename, **options)
        reply = {"ok": True, "plan": res.plan, "warnings": list(res.warnings), "source_format": res.source_format}
    except MemoryError:
        sys.stderr.write("MemoryError\n")
        return 3
    except Exception as exc:
        from motion.errors import WallbuilderError

        if isinstance(exc, WallbuilderError):
            reply = {"ok": False, "error": exc.to_dict()}
        else:
            sys.stderr.write(f"{type(exc).__name__}: {exc}\n")
            reply = {"ok": False, "error": {"code": "parse_failed", "path": "file",
                                            "message": f"the file could not be parsed ({type(exc).__name__}: {exc})"[:500]}}
    sys.stdout.write(json.dumps(reply) + "\n")
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(_child(*sys.argv[1:5]))
