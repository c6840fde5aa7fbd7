"""API keys and the per-key rate limit.

A key is ``wb_`` + 43 url-safe characters (256 random bits from :mod:`secrets`). Only its
sha256 is stored: with that much entropy a fast hash is safe (no dictionary to attack), and it
lets authentication be one indexed lookup.
"""
from __future__ import annotations

import hashlib
import secrets
import threading
import time
from dataclasses import dataclass

KEY_PREFIX = "wb_"
REVOKE_DELAY_S = 5.0  # [s] at most this long until a revoked key stops working in other processes


def generate_key() -> str:
    """A new random API key (shown to the user once)."""
    return KEY_PREFIX + secrets.token_urlsafe(32)


def hash_key(key: str) -> str:
    """The stored form of a key: sha256 hex digest."""
    return hashlib.sha256(key.encode("utf-8")).hexdigest()


@dataclass(frozen=True)
class Principal:
    """Who is calling: the key's id, its tenant and whether it may write the catalogue."""

    key_id: str
    tenant_id: str
    admin: bool


class TokenBucket:
    """Per-key token buckets: ``rate`` requests/s sustained, ``burst`` at once. Thread-safe.

    ``rate <= 0`` disables the limit. State is per process (one uvicorn worker: exact).
    """

    def __init__(self, rate: float, burst: float) -> None:
        self.rate = rate
        self.burst = max(burst, 1.0)
        self._state: dict[str, tuple[float, float]] = {}
        self._lock = threading.Lock()

    def take(self, key: str, now: float | None = None) -> float:
        """Take one token; return 0 if allowed, else the seconds to wait for the next token."""
        if self.rate <= 0:
            return 0.0
        now = time.monotonic() if now is None else now
        with self._lock:
            tokens = self._tokens(key, now)
            if tokens >= 1.0:
                self._state[key] = (tokens - 1.0, now)
                return 0.0
            self._state[key] = (tokens, now)
            return (1.0 - tokens) / self.rate


    def wait(self, key: str, now: float | None = None) -> float:
        """The seconds until ``key`` has a token again (0 if it has one now); takes nothing."""
        if self.rate <= 0:
            return 0.0
        now = time.monotonic() if now is None else now
        with self._lock:
            tokens = self._tokens(key, now)
        return 0.0 if tokens >= 1.0 else (1.0 - tokens) / self.rate

    def _tokens(self, key: str, now: float) -> float:
        """``key``'s tokens at ``now``: what it had, refilled at ``rate`` up to ``burst`` (lock held)."""
        tokens, last = self._state.get(key, (self.burst, now))
        return min(self.burst, tokens + (now - last) * self.rate)

    def __len__(self) -> int:
        return len(self._state)

    def forget_full(self, now: float | None = None) -> None:
        """Drop the buckets that have refilled (keeps the table small under many addresses)."""
        now = time.monotonic() if now is None else now
        with self._lock:
            for k, (tokens, last) in list(self._state.items()):
                if tokens + (now - last) * self.rate >= self.burst:
                    del self._state[k]


class KeyCache:
    """A short-lived cache of key hash -> :class:`Principal`, sparing a DB lookup per request.

    ``ttl`` [s] bounds how long a key revoked elsewhere (the CLI, another server process) keeps
    working in a running server; the process that revokes a key drops it at once
    (:meth:`drop_key`).
    """

    def __init__(self, ttl: float = REVOKE_DELAY_S, size: int = 10_000) -> None:
        self.ttl = ttl
        self.size = size
        self._data: dict[str, tuple[Principal, float]] = {}
        self._lock = threading.Lock()

    def get(self, key_hash: str) -> Principal | None:
        item = self._data.get(key_hash)
        if item is None or item[1] < time.monotonic():
            return None
        return item[0]

    def put(self, key_hash: str, principal: Principal) -> None:
        with self._lock:
            if len(self._data) >= self.size:
                self._data.clear()
            self._data[key_hash] = (principal, time.monotonic() + self.ttl)

    def drop_key(self, key_id: str) -> None:
        """Forget every cached principal of API key ``key_id`` (revoked)."""
        with self._lock:
            for h, (p, _) in list(self._data.items()):
                if p.key_id == key_id:
                    del self._data[h]

    def clear(self) -> None:
        with self._lock:
            self._data.clear()
