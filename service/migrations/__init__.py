"""Alembic migrations for the service's tables and the kbts catalogue tables."""
