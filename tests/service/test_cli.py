"""`wallbuilder keys create` prints a working key once and stores only its hash; `keys dev`
creates the development key on first start only."""
from __future__ import annotations

import os
import subprocess

from sqlalchemy import select

from tests.service.conftest import ROOT, prepare_database, wallbuilder_cmd


def _run(env, *args):
    p = subprocess.run(wallbuilder_cmd(*args), env=env, cwd=ROOT, capture_output=True, timeout=60)
    assert p.returncode == 0, p.stderr.decode() + p.stdout.decode()
    return p.stdout.decode()


def test_keys_create_and_dev(tmp_path):
    from service import crud
    from service.db import session_scope
    from service.models import ApiKey

    url = prepare_database(f"sqlite:///{tmp_path / 'keys.db'}")
    env = {**os.environ, "DATABASE_URL": url, "WALLBUILDER_VAR_DIR": str(tmp_path / "var")}
    key = _run(env, "keys", "create", "--tenant", "site-a", "--admin", "-q").strip()
    assert key.startswith("wb_") and len(key) > 40
    with session_scope(url) as s:
        p = crud.principal_for_key(s, key)
        assert p is not None and p.admin
        stored = s.scalars(select(ApiKey.key_hash)).all()
        assert key not in stored and all(len(h) == 64 for h in stored)
    out1 = _run(env, "keys", "dev")
    out2 = _run(env, "keys", "dev")
    dev_key = (tmp_path / "var" / "dev-api-key").read_text().strip()
    assert dev_key in out1 and dev_key in out2  # the same key on the second start
    assert oct((tmp_path / "var" / "dev-api-key").stat().st_mode & 0o777) == "0o600"
    with session_scope(url) as s:
        assert crud.principal_for_key(s, dev_key).admin
