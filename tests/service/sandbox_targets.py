"""Misbehaving 'parsers' for the sandbox tests (run only inside the sandbox's child process)."""
from __future__ import annotations


def spin(data: bytes, filename: str):
    while True:
        pass


def hog(data: bytes, filename: str):
    blocks = []
    while True:
        blocks.append(bytearray(50 * 2**20))


def segfault(data: bytes, filename: str):
    import ctypes

    ctypes.string_at(0)
