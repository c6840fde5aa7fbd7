"""Generate the example plans in this folder (run: python data/walls/make_examples.py).

Dimensions are in millimetres and chosen on the UK brick module (215 x 102.5 x 65 bricks,
10 mm joints: 225 mm per brick along a wall, 75 mm per course), measured on wall centre lines.
An outside length of n*225 - 10 mm around half-brick corners (centre line n*225 - 112.5)
lays whole bricks in every course.
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
T = 102.5  # half-brick wall [mm]
BRICK = "uk-215x102.5x65"
DEFAULTS = {"brick": BRICK, "mortar": "m4", "bond": "stretcher", "thickness": T,
            "bed_joint": 10, "head_joint": 10, "head_joint_tolerance": 2}


def plan(name, walls, boundary, reflectors):
    return {"schema": "wallbuilder/plan@1", "name": name, "units": "mm", "defaults": DEFAULTS,
            "site": {"boundary": boundary, "reflectors": reflectors}, "walls": walls, "pallets": "auto"}


def wall(id, start, end, height, openings=()):
    return {"id": id, "start": list(start), "end": list(end), "base_z": 0, "height": height,
            "openings": list(openings)}


def on_module(offset):
    """Snap an opening's offset so its sides fall on the bond: the masonry of the course that
    starts at a corner (outer face at -51.25 mm) ends at 225*i - 61.25 mm."""
    i = round((offset + 61.25) / 225)
    return 225 * i - 61.25


def door(id, offset, width=910, head=2100):
    # 910 = 4 bricks + 5 joints: a brick-module opening (4*225 + 10)
    return {"id": id, "kind": "door", "offset": on_module(offset), "width": width, "sill": 0, "head": head}


def window(id, offset, width=1135, sill=900, head=2100):
    # 1135 = 5*225 + 10
    return {"id": id, "kind": "window", "offset": on_module(offset), "width": width, "sill": sill, "head": head}


def garden_wall():
    # 20 bricks: 20*215 + 19*10 = 4490 mm long, 12 courses = 900 mm high
    return plan("garden wall", [wall("W1", (0, 0), (4490, 0), 900)],
                [[-3000, -3000], [8000, -3000], [8000, 3000], [-3000, 3000]],
                [[-2000, -2000, 500], [7000, -2000, 500], [2000, 2500, 500]])


def room():
    # outside 4490 x 3365 mm (20 and 15 bricks), centre lines 4387.5 x 3262.5 mm, 2400 mm high
    X, Y, H = 4387.5, 3262.5, 2400
    walls = [
        wall("S", (0, 0), (X, 0), H, [door("D1", 1000)]),
        wall("E", (X, 0), (X, Y), H, [window("N1", 1000)]),
        wall("N", (X, Y), (0, Y), H, [window("N2", 1600)]),
        wall("W", (0, Y), (0, 0), H),
    ]
    return plan("room", walls, [[-4000, -4000], [9000, -4000], [9000, 8000], [-4000, 8000]],
                [[-3000, -3000, 500], [8000, -3000, 500], [2000, 7000, 500]])


# Reflectors for the house: once the walls pass the laser's beam height (1.0 m) a station sees
# only the reflectors in its own room or on its own side, so the site has three outside each
# side of the house (on 1.0 m posts) and three inside every room, in its corners [mm].
_OUTSIDE = [[-5000, -5000], [6000, -5500], [18000, -5000], [18000, 4400], [18000, 14000], [6000, 14500],
            [-5000, 14000], [-5500, 4400]]
_ROOMS = [(0, 4106.25, 1181.25, 4443.75), (4106.25, 8268.75, 0, 4443.75), (8268.75, 12487.5, 0, 4443.75),
          (0, 4106.25, 4443.75, 8887.5), (4106.25, 8268.75, 4443.75, 8887.5), (8268.75, 12487.5, 4443.75, 8887.5)]
_INSET = 400  # [mm] from the wall centre lines into the room


def _room_reflectors(x0, x1, y0, y1):
    return [[x0 + _INSET, y0 + _INSET], [x1 - _INSET, y0 + _INSET], [x1 - _INSET, y1 - _INSET]]


HOUSE_REFLECTORS = ([[x, y, 1000] for x, y in _OUTSIDE] +
                    [[x, y, 1000] for room in _ROOMS for x, y in _room_reflectors(*room)])


def house():
    # outside 12590 x 8990 mm (56 x 40 bricks), centre lines 12487.5 x 8887.5 mm, 2700 mm high (36 courses)
    X, Y, H = 12487.5, 8887.5, 2700
    # T-junctions sit on the half-brick grid of the walls they meet (-56.25 + k*112.5 mm from a
    # corner), so the bond around them needs only three-quarter bats
    ym = 4443.75  # spine wall centre line
    x1, x2 = 4106.25, 8268.75  # cross walls
    walls = [
        wall("S", (0, 0), (X, 0), H, [window("S-W1", 1500), door("S-D1", 5700, 1135), window("S-W2", 9800)]),
        wall("E", (X, 0), (X, Y), H, [window("E-W1", 1500), window("E-W2", 6000)]),
        wall("N", (X, Y), (0, Y), H, [window("N-W1", 1500), door("N-D1", 5700, 1135), window("N-W2", 9800)]),
        wall("W", (0, Y), (0, 0), H, [window("W-W1", 1500), window("W-W2", 5000)]),
        wall("SPINE", (0, ym), (X, ym), H, [door("I-D1", 2000), door("I-D2", 10200)]),
        wall("C1", (x1, 0), (x1, ym), H, [door("I-D3", 2200)]),
        wall("C2", (x2, 0), (x2, ym), H, [door("I-D4", 2200)]),
        wall("C3", (x1, ym), (x1, Y), H, [door("I-D5", 1200)]),
        wall("C4", (x2, ym), (x2, Y), H, [door("I-D6", 1200)]),
        wall("C5", (x1, 1181.25), (0, 1181.25), H),
    ]
    return plan("house ground floor", walls,
                [[-6000, -6000], [19000, -6000], [19000, 15000], [-6000, 15000]],
                HOUSE_REFLECTORS)


def main() -> None:
    for name, doc in (("garden-wall", garden_wall()), ("room", room()), ("house", house())):
        (HERE / f"{name}.json").write_text(json.dumps(doc, indent=1) + "\n")
        print("wrote", HERE / f"{name}.json")


if __name__ == "__main__":
    main()
