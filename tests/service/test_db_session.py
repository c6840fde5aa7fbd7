"""service.db.session_scope: the error that made a rollback necessary is the one raised."""
from __future__ import annotations

import pytest
from sqlalchemy import text
from sqlalchemy.orm import Session

from service.db import dispose_all, session_scope


def test_a_failing_rollback_does_not_hide_the_error_that_caused_it(tmp_path, monkeypatch, caplog):
    url = f"sqlite:///{tmp_path / 'db.sqlite'}"

    def broken_rollback(self):
        raise RuntimeError("connection lost during rollback")

    monkeypatch.setattr(Session, "rollback", broken_rollback)
    try:
        with pytest.raises(ValueError, match="the caller's error"):
            with session_scope(url) as session:
                session.execute(text("select 1"))
                raise ValueError("the caller's error")
    finally:
        dispose_all()
    assert "rollback after an error failed" in caplog.text
