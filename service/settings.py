"""One typed settings object, read from the environment (and a ``.env`` file if present)."""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

ROOT = Path(__file__).resolve().parents[1]


class Settings(BaseSettings):
    """Service and CLI settings. Environment variables use the names in ``validation_alias``."""

    model_config = SettingsConfigDict(env_file=".env", extra="ignore", populate_by_name=True)

    database_url: str = Field(default=f"sqlite:///{ROOT / 'var' / 'wallbuilder.db'}", validation_alias="DATABASE_URL")
    data_dir: Path = Field(default=ROOT / "data", validation_alias="WALLBUILDER_DATA_DIR")
    var_dir: Path = Field(default=ROOT / "var", validation_alias="WALLBUILDER_VAR_DIR")
    robot_path: Path = Field(default=ROOT / "data" / "robots" / "construction-robot.yaml", validation_alias="WALLBUILDER_ROBOT")
    engine: str = Field(default="local", validation_alias="WALLBUILDER_ENGINE")
    broker_url: str = Field(default="amqp://guest:guest@127.0.0.1:5672//", validation_alias="WALLBUILDER_BROKER_URL")
    workers: int = Field(default=0, validation_alias="WALLBUILDER_WORKERS")
    upload_limit_bytes: int = Field(default=20 * 1024 * 1024, validation_alias="WALLBUILDER_UPLOAD_LIMIT")
    host: str = Field(default="127.0.0.1", validation_alias="WALLBUILDER_HOST")
    port: int = Field(default=8000, validation_alias="WALLBUILDER_PORT")


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process's settings (cached; tests call ``get_settings.cache_clear()``)."""
    return Settings()
