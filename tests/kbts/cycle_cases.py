"""What the cycle-rule tests (test_cycle_speed_rules.py, test_cycle_pass_release_rules.py) share:
the two bricks they resolve rules for, the servo period, the (pick, place) brick poses of
tests/motion/test_blend.py and the seed catalogue fixture."""
from __future__ import annotations

import pytest

from kbts.catalog import Catalog

UK, BLOCK = "uk-215x102.5x65", "block-440x215x100"
DT = 0.001  # [s] servo period
# (pick, place) brick poses (x, y, z [m], yaw [rad]) in the arm base frame (tests/motion/test_blend.py's)
CASES = [
    ((0.3, 0.7, 0.10, 0.0), (0.9, 0.0, 0.30, 0.3)),
    ((-0.6, 0.5, 0.05, 1.2), (0.8, -0.3, 0.45, -0.4)),
]


@pytest.fixture(scope="module")
def cat() -> Catalog:
    """The seed catalogue, once per module that imports this fixture."""
    return Catalog.from_seed()
