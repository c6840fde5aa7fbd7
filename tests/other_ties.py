"""numpy as another machine's, for tests of tie order: numpy's default sort is SIMD-dispatched,
and AVX-512, AVX2 and the baseline each order equal keys their own way. ``OtherTies`` stands in
for a module's ``np`` (monkeypatched): its ``argsort`` without ``kind="stable"`` orders equal keys
the other way round (the highest index first); everything else is numpy's."""
from __future__ import annotations

import numpy as np


class OtherTies:
    def __getattr__(self, name):
        return getattr(np, name)

    @staticmethod
    def argsort(a, axis=-1, kind=None, **kw):
        a = np.asarray(a)
        if kind == "stable" or a.ndim != 1:
            return np.argsort(a, axis=axis, kind=kind, **kw)
        return len(a) - 1 - np.argsort(a[::-1], kind="stable")  # (equal keys: the highest index first)
