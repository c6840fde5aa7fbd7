"""``GET /v1/health``: version, database and engine reachability (no key needed)."""
from __future__ import annotations

import importlib.util
import time

from fastapi import APIRouter, Request
from sqlalchemy import text

from service import __version__
from service.db import get_engine
from service.schemas import ComponentHealth, Health

router = APIRouter(tags=["health"])

PIPELINE_MODULES = {"plan_validation": "kbts.spec", "catalogue": "kbts.catalog.db", "site_planning": "kbts.pipeline",
                    "cad_import": "kbts.importers", "simulation": "sim.run"}
# the compiled servo tick (motion.control.fast): both halves built; without them jobs simulate
# at about half the speed
COMPILED_TICK_MODULES = ("motion.control._servo", "sim._plantstep")
ENGINE_PING_TTL = 5.0  # [s] cache of the engine's reachability (a broker round trip)


def _has(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


@router.get("/health", response_model=Health)
def health(request: Request) -> Health:
    state = request.app.state
    try:
        with get_engine(state.settings.database_url).connect() as conn:
            conn.execute(text("SELECT 1"))
        db = ComponentHealth(ok=True, detail=get_engine(state.settings.database_url).dialect.name)
    except Exception as exc:  # report, don't raise: health must answer
        db = ComponentHealth(ok=False, detail=f"{type(exc).__name__}")
    engine = state.engine
    cached = getattr(state, "engine_ping", None)
    now = time.monotonic()
    if cached is None or now - cached[0] > ENGINE_PING_TTL:
        ok = bool(engine is not None and engine.ping())
        state.engine_ping = cached = (now, ok)
    eng = ComponentHealth(ok=cached[1], detail=getattr(engine, "name", "none"))
    return Health(
        status="ok" if db.ok and eng.ok else "degraded",
        version=__version__,
        database=db,
        engine=eng,
        pipeline={**{name: _has(mod) for name, mod in PIPELINE_MODULES.items()},
                  "compiled_servo_tick": all(_has(m) for m in COMPILED_TICK_MODULES)},
        job_max_attempts=state.settings.job_max_attempts,
    )
