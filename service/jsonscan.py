"""Find the top-level members of a big JSON object without parsing it.

:func:`member_spans` reads a JSON object's text chunk by chunk (any iterable of bytes) and
returns, for each top-level member, the byte range of its value; the API then streams one
member (``GET /v1/jobs/{id}/result?part=plan``) straight from storage. Each chunk is scanned
with numpy (quotes, backslash runs, brackets, commas and colons), carrying the string, escape
and depth state across chunk boundaries: memory is one chunk, time linear.
"""
from __future__ import annotations

import json
from typing import Iterable

import numpy as np

_QUOTE, _BSLASH, _COMMA, _COLON = ord('"'), ord("\\"), ord(","), ord(":")
_DEPTH = np.zeros(256, np.int64)
_DEPTH[[ord("["), ord("{")]] = 1
_DEPTH[[ord("]"), ord("}")]] = -1


def member_spans(chunks: Iterable[bytes]) -> dict[tuple[int, int], tuple[int, int]]:
    """``{(key_start, key_end): (value_start, value_end)}``: byte offsets (ends exclusive,
    surrounding whitespace included) of each top-level member's key and value in the JSON
    object whose text ``chunks`` hold, in order. Assumes valid JSON (what the service stored)."""
    in_string = False
    bs_run = 0  # backslashes ending the previous chunk
    depth = 0
    offset = 0
    marks: list[tuple[int, int]] = []  # (position, byte): the object's braces, its ',' and ':'
    for chunk in chunks:
        a = np.frombuffer(chunk, np.uint8)
        n = a.size
        if n == 0:
            continue
        idx = np.arange(n)
        # a quote is escaped by an odd run of backslashes right before it (runs may start in
        # the previous chunk); backslashes occur only inside strings in valid JSON
        last_other = np.maximum.accumulate(np.where(a == _BSLASH, -1, idx))
        q = np.flatnonzero(a == _QUOTE)
        prev = last_other[np.maximum(q - 1, 0)]
        run = np.where(q > 0, q - 1 - prev, 0) + np.where((q == 0) | (prev < 0), bs_run, 0)
        real_q = q[run % 2 == 0]
        inside_after = (np.arange(1, real_q.size + 1) % 2 == 1) ^ in_string  # after each real quote
        pos = np.flatnonzero((_DEPTH[a] != 0) | (a == _COMMA) | (a == _COLON))
        k = np.searchsorted(real_q, pos)  # real quotes before each position
        inside = np.where(k > 0, inside_after[np.maximum(k - 1, 0)] if real_q.size else in_string, in_string)
        pos = pos[~inside]
        if pos.size:
            steps = _DEPTH[a[pos]]
            after = depth + np.cumsum(steps)
            before = after - steps
            sel = (((steps == 1) & (before == 0)) | ((steps == -1) & (after == 0))
                   | ((steps == 0) & (before == 1)))
            marks.extend((offset + int(p), int(a[p])) for p in pos[sel])
            depth = int(after[-1])
        if real_q.size:
            in_string = bool(inside_after[-1])
        tail = n - 1 - int(last_other[-1])
        bs_run = tail + (bs_run if last_other[-1] < 0 else 0)
        offset += n
    out: dict[tuple[int, int], tuple[int, int]] = {}
    key_start = colon = None
    for p, byte in marks:
        if byte == ord("{") and key_start is None:
            key_start = p + 1
        elif byte == _COLON:
            colon = p
        elif byte in (_COMMA, ord("}")):
            if colon is not None and key_start is not None:
                out[(key_start, colon)] = (colon + 1, p)
            key_start, colon = p + 1, None
            if byte == ord("}"):
                break
    return out


def find_member(spans: dict[tuple[int, int], tuple[int, int]], name: str, read) -> tuple[int, int] | None:
    """The value range of top-level member ``name`` (None if absent); ``read(start, end)``
    gives the bytes of a key's range."""
    for (ks, ke), span in spans.items():
        if ke - ks <= 4 * len(name) + 64 and json.loads(read(ks, ke)) == name:
            return span
    return None
