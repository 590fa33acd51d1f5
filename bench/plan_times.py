#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Planning time against the C-space construction alone: msum plan and plan --shortest on scenes.
"""Usage: bench/plan_times.py MSUM [--repeat K]

Scenes: the four of tests/data/scenes, and seeded mazes written here (a grid of rooms with one
door per wall, some closed, an L-shaped robot) of 4x4, 8x8 and 12x12 rooms. Each scene is planned
K times greedily and K times with --shortest (msum plan, JSON stats); the table gives medians of
ms_cspace (the C-obstacles: union of the obstacles and obstacles + (-robot) with the tight set),
ms_free_space (the free-space map and its components) and ms_search, and the search's share of
the plan. Prints markdown.
"""
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = os.path.join(ROOT, "tests", "data", "scenes")


def maze(rooms, seed):
    """Walls of a rooms x rooms grid of 10 x 10 rooms, 1 thick, doors 3 wide, 15% of them closed."""
    rng = random.Random(seed)
    obstacles = []

    def wall(x0, y0, x1, y1):
        obstacles.append({"__class__": "ObstaclePolygon", "poly": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]})

    size = rooms * 10
    for k in range(rooms + 1):  # horizontal walls at y = 10k, vertical at x = 10k
        for r in range(rooms):
            closed = k in (0, rooms) or rng.random() < 0.15
            for horizontal in (True, False):
                a, b = 10 * r, 10 * r + 10
                pieces = [(a, b)] if closed else [(a, a + 4), (a + 7, b)]
                for lo, hi in pieces:
                    if horizontal:
                        wall(lo, 10 * k, hi, 10 * k + 1)
                    else:
                        wall(10 * k, lo, 10 * k + 1, hi)
    robot = {"__class__": "RobotPolygon", "poly": [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]],
             "start": [2, 2], "end": [size - 5, size - 5]}
    return {"obstacles": obstacles, "robots": [robot]}


def run(msum, scene, shortest):
    args = [msum, "plan", scene] + (["--shortest"] if shortest else [])
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    msum = sys.argv[1]
    repeat = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 11
    scenes = [(name[:-5], os.path.join(SCENES, name)) for name in sorted(os.listdir(SCENES)) if name.endswith(".json")]
    tmp = tempfile.mkdtemp()
    for rooms in (4, 8, 12):
        path = os.path.join(tmp, f"maze{rooms}.json")
        with open(path, "w") as f:
            json.dump(maze(rooms, 20261225 + rooms), f)
        scenes.append((f"maze {rooms}x{rooms}", path))
    print(f"Medians of {repeat} runs of `msum plan` (ms).\n")
    print("| scene | obstacle vertices | search | reachable | path vertices | nodes | visibility tests | "
          "C-space ms | free space ms | search ms | search / C-space |")
    print("| --- | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for name, path in scenes:
        with open(path) as f:
            vertices = sum(len(o["poly"]) for o in json.load(f)["obstacles"])
        for shortest in (False, True):
            runs = [run(msum, path, shortest) for _ in range(repeat)]
            last = runs[-1]
            med = {k: statistics.median(r["stats"][k] for r in runs) for k in ("ms_cspace", "ms_free_space", "ms_search")}
            print(f"| {name} | {vertices} | {'shortest' if shortest else 'greedy'} | {last['reachable']} | "
                  f"{len(last.get('path', []))} | {last['stats']['nodes']} | {last['stats']['visibility_tests']} | "
                  f"{med['ms_cspace']:.3f} | {med['ms_free_space']:.3f} | {med['ms_search']:.3f} | "
                  f"{med['ms_search'] / med['ms_cspace']:.2f} |")


if __name__ == "__main__":
    main()
