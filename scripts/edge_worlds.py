#!/usr/bin/env python3
"""Worlds at the ends of the ranges the loader accepts, run with every planner.

usage: edge_worlds.py DYNAV [COUNT [SEED [OUT]]]   (defaults: 40 worlds, seed 1, a temporary folder)

Each world draws, from its own random stream, a robot model (grid,
holonomic, unicycle), an arena from 3 to 100 cells a side, the robot's
radius, limits at the ends of their ranges (max_speed 1 to 10 cells or 0.1
to 10 units a tick, max_accel 0.01 to 20, max_omega 0.05 to pi, max_alpha
0.05 to 2 pi, every heading from -2 pi to 2 pi), goal tolerance 0 to 2,
physics.substeps 1, 4 or 64, 0 to 8 obstacles of radius 0.1 to 1 at speeds
0 to 1, max_ticks 1 to 200, and lists every in-tree planner type.
Each is run for 3 runs with `dynav run`. A world fails when dynav is
killed by a signal or exits with anything but 0 or 2, when a run ends
`invalid` (an in-tree planner broke its robot's limits), or when it takes
longer than TIME_LIMIT seconds. Exit 2 is counted, not failed: the draw may
ask for what the loader refuses (more obstacles than fit), and the message
is then the loader's one line. Prints a line per failure and a summary;
exit 1 if any world failed.
"""
import csv
import glob
import os
import random
import subprocess
import sys
import tempfile
import time

TIME_LIMIT = 120.0
TWO_PI = 6.283185307179586
MODELS = ["grid", "holonomic", "unicycle"]
PLANNERS = ["astar", "astar-apf", "apf", "predictive", "oracle", "dwa", "orca", "social-force"]


def edge_world(index, rng):
    """The text of world `index`, drawn from rng."""
    pick = rng.choice
    model = pick(MODELS)
    width, height = pick([3, 4, 6, 12, 30, 100]), pick([3, 4, 6, 12, 30, 100])
    radius = pick([0.05, 0.3, 0.5])
    robot = ["model: %s" % model, "start: [0, 0]", "goal: [%d, %d]" % (width - 1, height - 1),
             "radius: %s" % radius, "goal_tolerance: %s" % pick([0, 0.5, 2])]
    if model == "grid":
        robot.append("max_speed: %d" % pick([1, 2, 10]))
    else:
        robot += ["max_speed: %s" % pick([0.1, 1, 3, 10]), "max_accel: %s" % pick([0.01, 0.5, 20])]
        if model == "unicycle":
            robot += ["max_omega: %s" % pick([0.05, 1, TWO_PI / 2]), "max_alpha: %s" % pick([0.05, 0.5, TWO_PI]),
                      "heading: %s" % pick([-TWO_PI, 0, 3.14, TWO_PI])]
    obstacles = "count: %d, radius: %s, max_speed: %s, speed: %s, spawn_clearance: %s" % (
        pick([0, 1, 3, 8]), pick([0.1, 0.5, 1.0]), pick([0, 0.5, 1.0]), pick(["fixed", "uniform"]), pick([0, 0.5]))
    planners = "".join("  P%d: {type: %s}\n" % (k, t) for k, t in enumerate(PLANNERS))
    return ("name: edge-%d\nseed: %d\nruns: 3\nmax_ticks: %d\narena: {width: %d, height: %d}\n"
            "robot: {%s}\nobstacles: {%s}\nphysics: {substeps: %d}\nplanners:\n%s") % (
        index, rng.randrange(1 << 30), pick([1, 50, 200]), width, height, ", ".join(robot), obstacles,
        pick([1, 4, 64]), planners)


def run_world(dynav, path, out):
    """(exit code or -signal, invalid runs, seconds, first line of stderr)."""
    start = time.perf_counter()
    try:
        done = subprocess.run([dynav, "run", path, "--quiet", "--out", out], capture_output=True, text=True,
                              timeout=TIME_LIMIT)
        code, err = done.returncode, done.stderr
    except subprocess.TimeoutExpired:
        code, err = None, "over %.0f s" % TIME_LIMIT
    seconds = time.perf_counter() - start
    invalid = 0
    for runs in glob.glob(os.path.join(out, "*", "runs.csv")):
        with open(runs, newline="") as f:
            invalid += sum(1 for row in csv.DictReader(f) if row["outcome"] == "invalid")
    return code, invalid, seconds, (err.strip().splitlines() or [""])[0]


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        sys.exit(0 if len(sys.argv) > 1 else 2)
    dynav = os.path.abspath(sys.argv[1])
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    folder = sys.argv[4] if len(sys.argv) > 4 else tempfile.mkdtemp(prefix="dynav-edge-")
    os.makedirs(folder, exist_ok=True)
    rng = random.Random(seed)
    failed, refused, ran, slowest = [], 0, 0, (0.0, "")
    for k in range(count):
        path = os.path.join(folder, "edge-%03d.yaml" % k)
        with open(path, "w") as f:
            f.write(edge_world(k, rng))
        code, invalid, seconds, err = run_world(dynav, path, os.path.join(folder, "out-%03d" % k))
        slowest = max(slowest, (seconds, path))
        if code == 2:
            refused += 1
        elif code == 0 and invalid == 0:
            ran += 1
        else:
            failed.append(path)
            print("FAIL %s: exit %s, %d invalid runs, %.1f s: %s" % (path, code, invalid, seconds, err), flush=True)
        print("[%d/%d] %s" % (k + 1, count, path), file=sys.stderr, flush=True)
    print("edge worlds (seed %d): %d ran with every planner, %d refused by the loader (exit 2), %d failed; "
          "slowest %.1f s (%s); worlds in %s" % (seed, ran, refused, len(failed), slowest[0], slowest[1], folder))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
