"""JSON from clients, bounded before and while it is parsed.

``json.loads`` alone is not safe for hostile input: nesting 1,000 deep raises ``RecursionError``
(and a structure just under that depth makes every later recursive step -- validation,
``json.dumps``, the database driver -- a RecursionError waiting to happen), an integer of more
than 4,300 digits raises ``ValueError``, and ``"\\u0000"`` parses into a string no PostgreSQL text
column can hold. :func:`loads` bounds all three and raises :class:`service.errors.InvalidRequest`
(422) naming what was wrong. :class:`SafeJSONRoute` makes FastAPI's own body parsing use it.
"""
from __future__ import annotations

import json
import re
from typing import Any, Callable

import numpy as np
from fastapi import HTTPException
from fastapi.routing import APIRoute
from starlette.requests import Request

from service.errors import InvalidRequest

MAX_DEPTH = 32  # arrays/objects nested in one document (a plan needs 5)
MAX_INT_DIGITS = 40  # digits in a row in a number literal (2**128 has 39; a double needs 17)

# a JSON string literal (escapes included); brackets inside strings are not nesting
_STRING = re.compile(rb'"(?:[^"\\]|\\.)*"', re.S)
_OPEN = np.zeros(256, np.int8)
_OPEN[[ord("["), ord("{")]] = 1
_OPEN[[ord("]"), ord("}")]] = -1


def _string_quotes(a: np.ndarray, data: bytes) -> np.ndarray | None:
    """Indices of the quotes that open or close JSON strings (sorted), or None when the text
    has backslashes (an escaped quote needs the regex path)."""
    if b"\\" in data:
        return None
    return np.flatnonzero(a == ord('"'))


def _outside(positions: np.ndarray, quotes: np.ndarray) -> np.ndarray:
    """Which of ``positions`` lie outside string literals (an even number of quotes before)."""
    return np.searchsorted(quotes, positions) % 2 == 0


def nesting_depth(data: bytes) -> int:
    """The deepest nesting of arrays and objects in the JSON text ``data`` (0 for a scalar),
    without parsing it: brackets inside string literals do not count. Vectorised (numpy):
    linear in ``len(data)``, ~50 ms for 20 MB."""
    if not data:
        return 0
    a = np.frombuffer(data, np.uint8)
    steps = _OPEN[a]
    where = np.flatnonzero(steps)
    if where.size == 0:
        return 0
    quotes = _string_quotes(a, data)
    if quotes is None:  # escapes: strip the strings with the regex
        stripped = _STRING.sub(b'""', data)
        steps = _OPEN[np.frombuffer(stripped, np.uint8)]
        nz = steps[steps != 0]
    else:
        nz = steps[where[_outside(where, quotes)]] if quotes.size else steps[where]
    if nz.size == 0:
        return 0
    return int(np.cumsum(nz, dtype=np.int64).max())


_LONG_RUN = re.compile(rb"[0-9]{%d,}" % (MAX_INT_DIGITS + 1))


def longest_digit_run(data: bytes) -> int:
    """The length of the longest run of digits outside string literals if it is longer than
    :data:`MAX_INT_DIGITS`, else 0. Vectorised: the runs' starts and ends from the edges of
    the digit mask."""
    if not data:
        return 0
    a = np.frombuffer(data, np.uint8)
    digit = np.empty(a.size + 2, np.int8)
    digit[0] = digit[-1] = 0
    np.less(a - np.uint8(48), 10, out=digit[1:-1], casting="unsafe")
    edges = np.flatnonzero(np.diff(digit))  # alternately a run's start and its end
    starts, ends = edges[0::2], edges[1::2]
    long = (ends - starts) > MAX_INT_DIGITS
    if not long.any():
        return 0
    quotes = _string_quotes(a, data)
    if quotes is None:  # escapes: look again with the strings stripped
        m = _LONG_RUN.search(_STRING.sub(b'""', data))
        return 0 if m is None else len(m.group())
    outside = _outside(starts[long], quotes)
    return int((ends[long] - starts[long])[outside].max()) if outside.any() else 0


def first_nul(obj: Any, path: str = "$") -> str | None:
    """The JSON path of the first string (key or value) in ``obj`` holding a NUL character, or
    None. Iterative (no recursion on hostile depth)."""
    stack: list[tuple[Any, str]] = [(obj, path)]
    while stack:
        node, p = stack.pop()
        if isinstance(node, str):
            if "\x00" in node:
                return p
        elif isinstance(node, dict):
            for k, v in reversed(list(node.items())):
                kp = f"{p}.{k}" if p != "$" else str(k)
                if isinstance(k, str) and "\x00" in k:
                    return kp
                stack.append((v, kp))
        elif isinstance(node, (list, tuple)):
            for i in range(len(node) - 1, -1, -1):
                stack.append((node[i], f"{p}[{i}]" if p != "$" else f"[{i}]"))
    return None


def _json_path(prefix: str, inner: str) -> str:
    if inner == "$":
        return prefix
    if prefix == "$":
        return inner
    return f"{prefix}{inner}" if inner.startswith("[") else f"{prefix}.{inner}"


def loads(data: bytes | str, *, where: str = "$", code: str = "malformed_json") -> Any:
    """Parse client JSON with bounded nesting (:data:`MAX_DEPTH`) and integer size
    (:data:`MAX_INT_DIGITS`), and no NUL characters in any string. Every failure is an
    ``InvalidRequest`` (422) whose path is ``where`` (or the field holding the NUL)."""
    raw = data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data
    depth = nesting_depth(raw)
    if depth > MAX_DEPTH:
        raise InvalidRequest(f"JSON nested {depth} deep; at most {MAX_DEPTH} levels are accepted",
                             code="json_too_deep", path=where)
    digits = longest_digit_run(raw)  # of an integer, a fraction or an exponent
    if digits:
        raise InvalidRequest(f"a number of {digits} digits in a row; at most {MAX_INT_DIGITS} are accepted",
                             code="number_too_large", path=where)
    try:
        doc = json.loads(data)
    except UnicodeDecodeError:
        raise InvalidRequest("the body is not UTF-8 text", code=code, path=where) from None
    except json.JSONDecodeError as exc:
        raise InvalidRequest(f"malformed JSON at line {exc.lineno} column {exc.colno}: {exc.msg}",
                             code=code, path=where) from None
    except (RecursionError, ValueError) as exc:  # belt and braces: never a 500 from parsing
        raise InvalidRequest(f"the JSON could not be read: {type(exc).__name__}", code=code, path=where) from None
    if b"\\u0000" in raw or b"\\U0000" in raw:
        nul = first_nul(doc)
        if nul is not None:
            raise InvalidRequest("text may not contain NUL (\\u0000) characters", code="nul_character",
                                 path=_json_path(where, nul))
    return doc


class _SafeJSONRequest(Request):
    async def json(self) -> Any:
        if not hasattr(self, "_json"):
            body = await self.body()
            try:
                self._json = loads(body)
            except InvalidRequest as exc:
                # FastAPI re-raises an HTTPException from body parsing as it is; the app's
                # handler turns this one back into the error body with its code and path
                raise ClientJSONError(exc) from None
        return self._json


class ClientJSONError(HTTPException):
    """Body JSON refused by :func:`loads` inside FastAPI's request parsing (carries the
    ``InvalidRequest`` for the app's error handler)."""

    def __init__(self, error: InvalidRequest) -> None:
        super().__init__(status_code=422, detail=error.message)
        self.error = error


class SafeJSONRoute(APIRoute):
    """An ``APIRoute`` whose JSON bodies are read with :func:`loads`."""

    def get_route_handler(self) -> Callable:
        handler = super().get_route_handler()

        async def safe_handler(request: Request):
            return await handler(_SafeJSONRequest(request.scope, request.receive))

        return safe_handler
