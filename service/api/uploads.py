"""Reading plan uploads: a size limit enforced while reading, and content checked against the
declared type before any parser sees it."""
from __future__ import annotations

import re
from pathlib import PurePath
from typing import AsyncIterator

from service.api import safejson
from service.errors import InvalidRequest, PayloadTooLarge, UnsupportedMediaType

# media types accepted for each plan file suffix: the registered ones (IANA: application/json;
# image/vnd.dxf; application/p21 for ISO 10303-21, which IFC files are, and what Python's
# mimetypes -- so httpx and requests -- send for .ifc; model/step), the common unregistered
# ones, and what browsers send when they do not know (octet-stream or nothing)
ACCEPTED_TYPES: dict[str, set[str]] = {
    ".json": {"application/json", "text/json", "text/plain", "application/octet-stream", ""},
    ".dxf": {"image/vnd.dxf", "application/dxf", "image/x-dxf", "application/x-dxf", "text/plain",
             "application/octet-stream", ""},
    ".ifc": {"application/p21", "model/step", "application/step", "application/x-step", "application/ifc",
             "application/x-ifc", "model/ifc", "text/plain", "application/octet-stream", ""},
}
BINARY_DXF_SENTINEL = b"AutoCAD Binary DXF\r\n\x1a\x00"


def too_large(limit: int) -> PayloadTooLarge:
    return PayloadTooLarge(f"the upload exceeds the limit of {limit} bytes", code="payload_too_large")


def check_declared_length(content_length: str | None, limit: int) -> None:
    if content_length and content_length.strip().isdigit() and int(content_length) > limit:
        raise too_large(limit)


async def limited(stream: AsyncIterator[bytes], limit: int) -> AsyncIterator[bytes]:
    """Pass the chunks of ``stream`` on, raising ``PayloadTooLarge`` once more than ``limit`` bytes came."""
    seen = 0
    async for chunk in stream:
        seen += len(chunk)
        if seen > limit:
            raise too_large(limit)
        yield chunk


async def read_all(stream: AsyncIterator[bytes]) -> bytes:
    buf = bytearray()
    async for chunk in stream:
        buf += chunk
    return bytes(buf)


def base_media_type(value: str | None) -> str:
    return (value or "").split(";", 1)[0].strip().lower()


MAX_FILENAME = 200  # characters kept of an uploaded file's name (the column holds 255)
_UNSAFE_CHARS = re.compile(r"[\x00-\x1f\x7f<>:\"|?*]")


def safe_filename(name: str | None) -> str:
    """The base name of a client's file name, safe to store and show: no directories (``/`` or
    ``\\``), no control characters (CR, LF, NUL) or characters Windows forbids, no leading dots,
    at most :data:`MAX_FILENAME` characters (the suffix kept). Empty if nothing is left."""
    base = re.split(r"[/\\]", name or "")[-1]
    base = _UNSAFE_CHARS.sub("_", base).strip().lstrip(".").strip()
    if len(base) > MAX_FILENAME:
        suffix = PurePath(base).suffix[:16]
        base = base[: MAX_FILENAME - len(suffix)] + suffix
    return base


def suffix_of(filename: str | None) -> str:
    if not filename:
        raise InvalidRequest("the uploaded file needs a file name ending in .json, .dxf or .ifc",
                             code="missing_filename", path="file")
    suffix = PurePath(filename).suffix.lower()
    if suffix not in ACCEPTED_TYPES:
        raise UnsupportedMediaType(f"plan files are .json, .dxf or .ifc, not {suffix or 'no suffix'!r}",
                                   code="unsupported_format", path="file")
    return suffix


def check_content(data: bytes, suffix: str, declared: str) -> None:
    """The declared part type must suit the suffix, and the bytes must look like that format."""
    if declared not in ACCEPTED_TYPES[suffix]:
        raise UnsupportedMediaType(f"a {suffix} file cannot be declared as {declared!r}",
                                   code="content_type_mismatch", path="file")
    head = data[:4096].lstrip(b"\xef\xbb\xbf").lstrip()
    ok = {
        ".json": head[:1] in (b"{", b"["),
        ".dxf": data.startswith(BINARY_DXF_SENTINEL) or (head[:1] == b"0" and b"SECTION" in head[:64]),
        ".ifc": head.startswith(b"ISO-10303-21"),
    }[suffix]
    if not ok:
        raise UnsupportedMediaType(f"the file's content is not {suffix[1:].upper()}", code="content_mismatch", path="file")


def parse_json_body(data: bytes) -> dict:
    """A JSON request body as a dict; malformed, too deep or oversized JSON is a 422 naming the
    line and column or the field (:func:`service.api.safejson.loads`)."""
    doc = safejson.loads(data)
    if not isinstance(doc, dict):
        raise InvalidRequest("a plan document is a JSON object", code="invalid_plan", path="$")
    return doc
