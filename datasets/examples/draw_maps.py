#!/usr/bin/env python3
"""Draws the hand-made example worlds' ROS maps (PGM + YAML), so they can be checked and redrawn.

Each map is 48 m x 24 m at 0.25 m per cell with its origin at (0, 0). A cell is lethal (0, black)
when its centre lies in one of the map's boxes, else free (254). The boxes are the ones the tests
in tests/core/test_multi_hypothesis.cpp build in code (goalEdgeWall, goalEdgeRoutes), and a test
checks that each problem file plans exactly like its world built there.

    python3 datasets/examples/draw_maps.py    # rewrites goal_edge*/maps/*
"""
import os

RES, W_M, H_M = 0.25, 48.0, 24.0
WALL = (22.0, 6.0, 30.0, 24.0)   # secondary only: from the top edge down to y = 6 m
BLOCK = (10.0, 7.5, 16.0, 16.0)  # both maps: makes a route over and a route under it

WORLDS = {
    "goal_edge": {"primary": [], "secondary": [WALL]},
    "goal_edge_routes": {"primary": [BLOCK], "secondary": [BLOCK, WALL]},
}

YAML = """image: {name}.pgm
resolution: 0.25
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
"""


def draw(boxes):
    w, h = round(W_M / RES), round(H_M / RES)
    rows = []
    for row in range(h):  # PGM rows run from the top (largest y) down
        cy = h - 1 - row
        y = (cy + 0.5) * RES
        line = bytearray()
        for cx in range(w):
            x = (cx + 0.5) * RES
            inside = any(x0 <= x <= x1 and y0 <= y <= y1 for x0, y0, x1, y1 in boxes)
            line.append(0 if inside else 254)
        rows.append(bytes(line))
    return b"P5\n%d %d\n255\n" % (w, h) + b"".join(rows)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for world, maps in WORLDS.items():
        folder = os.path.join(here, world, "maps")
        os.makedirs(folder, exist_ok=True)
        for name, boxes in maps.items():
            with open(os.path.join(folder, name + ".pgm"), "wb") as f:
                f.write(draw(boxes))
            with open(os.path.join(folder, name + ".yaml"), "w") as f:
                f.write(YAML.format(name=name))
            print(f"{world}/maps/{name}.pgm")


if __name__ == "__main__":
    main()
