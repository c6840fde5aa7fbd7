"""The renders' background (issue 16 item 4): where nothing is drawn (depth at the far plane) a
sky gradient replaces MuJoCo's black; drawn pixels keep their colour."""
from __future__ import annotations

import numpy as np

from sim.render import SKY_HORIZON, SKY_TOP, _with_sky

COLOUR_TOL = 2  # [0-255] rounding of the gradient


def test_sky_fills_only_the_far_plane() -> None:
    img = np.zeros((40, 30, 3), dtype=np.uint8)
    img[20:, :] = (200, 100, 50)  # something drawn in the lower half
    depth = np.full((40, 30), 50.0)  # [m] far plane
    depth[20:, :] = 7.5
    out = _with_sky(img, depth)
    assert np.array_equal(out[20:], img[20:])
    assert np.allclose(out[0, 0], np.array(SKY_TOP) * 255, atol=COLOUR_TOL)
    assert out[19, 0].tolist() != out[0, 0].tolist()  # a gradient toward the horizon colour
    below = np.array(SKY_HORIZON) * 255
    assert np.linalg.norm(out[19, 0] - below) < np.linalg.norm(out[0, 0] - below)
    assert out.dtype == np.uint8 and img[0, 0].tolist() == [0, 0, 0]  # the input is not changed


def test_nothing_far_is_left_as_it_is() -> None:
    img = np.full((8, 8, 3), 90, dtype=np.uint8)
    assert np.array_equal(_with_sky(img, np.zeros((8, 8))), img)
