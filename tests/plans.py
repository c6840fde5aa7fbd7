"""Small plan documents for the tests of the machinery around a plan (CLI, batch, jobs, renders):
planned and simulated in seconds, where a test of what surrounds the planner would otherwise pay
for the garden's (246 bricks) or the room's (1920 bricks) whole plan."""
from __future__ import annotations

import json
from pathlib import Path


def short_wall(name: str, length_mm: float, height_mm: float = 150) -> dict:
    """A plan document of one short stretcher wall (665 mm: 3 bricks a course, 150 mm: 2 courses)
    on a small open site with its reflectors: planned (one stop) and simulated in seconds, for
    the tests of the machinery around a job (batch, renders), not of the robot."""
    return {
        "schema": "wallbuilder/plan@1", "name": name, "units": "mm",
        "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "bond": "stretcher",
                     "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2},
        "site": {"boundary": [[-3000, -3000], [5000, -3000], [5000, 3000], [-3000, 3000]],
                 "reflectors": [[-2500, -2500, 500], [4500, -2500, 500], [1000, 2500, 500]]},
        "walls": [{"id": "W1", "start": [0, 0], "end": [length_mm, 0], "height": height_mm, "thickness": 102.5}],
        "pallets": "auto",
    }


def write_short_wall(path: Path, name: str = "short wall", length_mm: float = 665, height_mm: float = 150) -> Path:
    """:func:`short_wall` written to ``path`` (JSON); the path."""
    path.write_text(json.dumps(short_wall(name, length_mm, height_mm)))
    return path
