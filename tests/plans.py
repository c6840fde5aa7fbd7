"""Small plan documents for the tests of the machinery around a plan (CLI, batch, jobs, renders):
planned and simulated in seconds, where a test of what surrounds the planner would otherwise pay
for the garden's (246 bricks) or the room's (1920 bricks) whole plan; and plan documents that
more than one test file builds its case on (:func:`turned_u`)."""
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


def turned_u() -> dict:
    """A U of three low walls (450 mm) turned off the site's axes: the case where the cheapest
    mortar-applicator mount put the applicator in the arm's way at the end bricks
    (tests of the mount choice and its collision cull)."""
    return {"schema": "wallbuilder/plan@1", "units": "mm", "name": "turned U",
            "defaults": {"brick": "uk-215x102.5x65", "mortar": "m4", "thickness": 102.5},
            "walls": [{"id": "W1", "start": [-1655.6, -3405.9], "end": [0, 0], "height": 450},
                      {"id": "W2", "start": [0, 0], "end": [-3561.5, 1731.3], "height": 450},
                      {"id": "W3", "start": [-3561.5, 1731.3], "end": [-5217.1, -1674.6], "height": 450}]}
