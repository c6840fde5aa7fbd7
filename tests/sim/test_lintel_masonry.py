"""Lintels in the masonry the free motions keep above (issue 18): once the crew has set a lintel,
the simulation's next cycles (:func:`sim.execute.phases.brick.laid_masonry`) and the exported
program trajectories (:func:`kbts.program_trajectories.program_cycles`) weigh it as they weigh
the bricks laid."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from kbts.program import Place, SetLintel
from sim.execute.executor import Execution
from sim.execute.phases.brick import laid_masonry

BRICK = (0.215, 0.1025, 0.065)  # [m]
LINTEL = (1.2, 0.1, 0.15)  # [m] length, width, height


def _place(bid: str, x: float) -> Place:
    return Place("S1", bid, "uk", (x, 1.0, 0.4, 0.0), BRICK, 2.5, None)


def test_a_lintel_the_crew_sets_joins_the_masonry_of_the_next_cycles():
    placed = []
    ex = SimpleNamespace(report=SimpleNamespace(bricks=[SimpleNamespace(id="b1", placed=True)], lintels=[],
                                                warnings=[]),
                         rig=SimpleNamespace(sim=SimpleNamespace(place_static=lambda p, s: placed.append(p)),
                                             plant=SimpleNamespace(time=1.0)),
                         laid=[_place("b1", 0.0)])
    lt = SetLintel("S1", "L1", (0.6, 1.0, 0.55, 0.0), LINTEL, 40.0, ("b1",))
    Execution._set_lintel(ex, lt)
    assert placed and ex.report.lintels[0]["set"]
    m = laid_masonry(ex, _place("b2", 0.225), np.eye(4), 0.0)
    assert len(m.centres) == 2
    i = int(np.argmax(m.half[:, 0]))
    assert np.allclose(m.half[i], 0.5 * np.array(LINTEL)) and np.allclose(m.centres[i], (0.6, 1.0, 0.55))


def test_a_lintel_not_set_stays_out():
    ex = SimpleNamespace(report=SimpleNamespace(bricks=[], lintels=[], warnings=[]),
                         rig=SimpleNamespace(sim=SimpleNamespace(place_static=lambda p, s: None), plant=SimpleNamespace(time=1.0)),
                         laid=[_place("b1", 0.0)])
    Execution._set_lintel(ex, SetLintel("S1", "L1", (0.6, 1.0, 0.55, 0.0), LINTEL, 40.0, ("b9",)))
    assert len(ex.laid) == 1


def test_exported_trajectories_keep_above_a_lintel_set_before(monkeypatch):
    import kbts.program_trajectories as pt
    from motion.pickplace import CycleParams
    from motion.robot import load_robot

    seen = []

    def fake_cycle(arm, pick, place, params, start_q=None, masonry=None):
        seen.append(masonry)
        q = np.tile(np.asarray(start_q, float), (2, 1))
        return SimpleNamespace(t=np.array([0.0, 0.1]), q=q, qd=0 * q, qdd=0 * q, duration=0.1)

    monkeypatch.setattr(pt, "brick_cycle", fake_cycle)
    box = {"along": BRICK[0], "width": BRICK[1], "height": BRICK[2], "yaw": 0.0, "z": 0.4, "y": 1.0}
    doc = {"stations": [{"id": "S1", "x": 0.0, "y": 0.0, "yaw": 0.0}],
           "bricks": [{"id": "b1", "x": 0.0, **box}, {"id": "b2", "x": 0.225, **box}],
           "lintels": [{"id": "L1", "x": 0.6, "y": 1.0, "z": 0.55, "yaw": math.pi / 2, "length": LINTEL[0],
                        "width": LINTEL[1], "height": LINTEL[2]}],
           "program": [{"task": "pick", "brick": "b1", "pose": [1.0, 0.0, 0.1, 0.0]},
                       {"task": "place", "brick": "b1", "station": "S1", "pose": [0.0, 1.0, 0.4, 0.0]},
                       {"task": "set_lintel", "station": "S1", "lintel": "L1", "pose": [0.6, 1.0, 0.55, 0.0]},
                       {"task": "pick", "brick": "b2", "pose": [1.0, 0.0, 0.1, 0.0]},
                       {"task": "place", "brick": "b2", "station": "S1", "pose": [0.225, 1.0, 0.4, 0.0]}]}
    cycles, warnings = pt.program_cycles(doc, load_robot(), params=CycleParams())
    assert len(cycles) == 2 and not warnings
    assert seen[0] is None  # nothing laid before the first brick
    m = seen[1]
    assert len(m.centres) == 2  # the first brick and the lintel
    i = int(np.argmax(m.half[:, 0]))
    assert np.allclose(m.half[i], 0.5 * np.array(LINTEL))
