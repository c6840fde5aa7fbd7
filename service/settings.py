"""One typed settings object, read from the environment (and a ``.env`` file if present)."""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

ROOT = Path(__file__).resolve().parents[1]


class Settings(BaseSettings):
    """Service and CLI settings. Environment variables use the names in ``validation_alias``."""

    model_config = SettingsConfigDict(env_file=".env", extra="ignore", populate_by_name=True)

    # empty: the embedded SQLite file ``<var_dir>/wallbuilder.db``
    database_url: str = Field(default="", validation_alias="DATABASE_URL")
    var_dir: Path = Field(default=ROOT / "var", validation_alias="WALLBUILDER_VAR_DIR")  # local state: DB, dev key
    robot_path: Path = Field(default=ROOT / "data" / "robots" / "construction-robot.yaml", validation_alias="WALLBUILDER_ROBOT")
    engine: str = Field(default="local", validation_alias="WALLBUILDER_ENGINE")
    broker_url: str = Field(default="amqp://guest:guest@127.0.0.1:5672//", validation_alias="WALLBUILDER_BROKER_URL")
    workers: int = Field(default=0, validation_alias="WALLBUILDER_WORKERS")
    upload_limit_bytes: int = Field(default=20 * 1024 * 1024, validation_alias="WALLBUILDER_UPLOAD_LIMIT")
    host: str = Field(default="127.0.0.1", validation_alias="WALLBUILDER_HOST")
    port: int = Field(default=8000, validation_alias="WALLBUILDER_PORT")
    # --- service (owner: service helper) ---
    rate_limit_per_s: float = Field(default=50.0, validation_alias="WALLBUILDER_RATE_LIMIT")  # [1/s] per key; <= 0 disables
    rate_limit_burst: float = Field(default=200.0, validation_alias="WALLBUILDER_RATE_BURST")  # requests at once
    # failed authentications (a key that is unknown or revoked) per client address: after
    # ``auth_fail_burst`` of them, one more per 1/``auth_fail_per_s`` seconds; <= 0 disables
    auth_fail_per_s: float = Field(default=1.0, validation_alias="WALLBUILDER_AUTH_FAIL_RATE")  # [1/s]
    auth_fail_burst: float = Field(default=20.0, validation_alias="WALLBUILDER_AUTH_FAIL_BURST")
    # per tenant: queued + running jobs at once (0: no limit); a POST past it is 429 too_many_jobs
    tenant_max_active_jobs: int = Field(default=20, validation_alias="WALLBUILDER_TENANT_MAX_JOBS")
    # per tenant: bytes of stored plans, results and artifacts (0: no limit); past it, new plans
    # and jobs are 409 storage_quota_exceeded
    tenant_max_bytes: int = Field(default=10 * 1024**3, validation_alias="WALLBUILDER_TENANT_MAX_BYTES")
    celery_queue: str = Field(default="wallbuilder", validation_alias="WALLBUILDER_QUEUE")
    job_max_attempts: int = Field(default=3, validation_alias="WALLBUILDER_JOB_MAX_ATTEMPTS")
    heartbeat_s: float = Field(default=2.0, validation_alias="WALLBUILDER_HEARTBEAT")  # [s] runner heartbeat period
    stale_after_s: float = Field(default=30.0, validation_alias="WALLBUILDER_STALE_AFTER")  # [s] no heartbeat -> dead runner
    job_timeout_s: float = Field(default=6 * 3600.0, validation_alias="WALLBUILDER_JOB_TIMEOUT")  # [s] a running job past this fails
    # every job process: address-space limit [B] (0: none); recycled after this many jobs (0:
    # never) or once its peak resident memory passed this [B] (0: never)
    job_memory_bytes: int = Field(default=6 * 1024**3, validation_alias="WALLBUILDER_JOB_MEMORY")
    worker_max_jobs: int = Field(default=100, validation_alias="WALLBUILDER_WORKER_MAX_JOBS")
    worker_max_rss_bytes: int = Field(default=1024**3, validation_alias="WALLBUILDER_WORKER_MAX_RSS")
    sandbox_timeout_s: float = Field(default=60.0, validation_alias="WALLBUILDER_SANDBOX_TIMEOUT")  # [s] CAD parse wall time
    sandbox_memory_bytes: int = Field(default=2 * 1024**3, validation_alias="WALLBUILDER_SANDBOX_MEMORY")  # [B] CAD parse address space
    telemetry: bool = Field(default=False, validation_alias="WALLBUILDER_TELEMETRY")  # FastAPI's OpenTelemetry
    # Fault injection for tests and benchmarks only: sleep this long [s] at each job stage
    # (cancellation is still checked while sleeping). 0 in normal use.
    job_stage_delay_s: float = Field(default=0.0, validation_alias="WALLBUILDER_JOB_STAGE_DELAY")

    @model_validator(mode="after")
    def _default_database(self) -> "Settings":
        if not self.database_url:
            self.database_url = f"sqlite:///{self.var_dir / 'wallbuilder.db'}"
        return self


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process's settings (cached; tests call ``get_settings.cache_clear()``)."""
    return Settings()
