"""What a tick stepped from Python costs: Table I, runs 0-19, a trivial policy
(one diagonal step toward the goal, every tick), timed per tick.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_tick.py [REPEATS]

Compare with tick_bench's BM_StepTick (the same world stepped from C++ with
planner A); docs/PERFORMANCE.md has both.
"""
import os
import sys
import time

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def diagonal(sim):
    x, y = sim.robot_cell
    gx, gy = sim.goal
    return ((gx > x) - (gx < x), (gy > y) - (gy < y))


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    world = dynav.load_world(os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml"))
    best = None
    for _ in range(repeats):
        ticks = 0
        start = time.process_time()
        for run in range(20):
            sim = dynav.Simulation(world, run=run)
            while sim.step(diagonal(sim)) == "running":
                pass
            ticks += sim.tick
        per_tick = (time.process_time() - start) / ticks
        best = per_tick if best is None else min(best, per_tick)
        print("%d ticks, %.2f us per tick (CPU)" % (ticks, per_tick * 1e6))
    print("best: %.2f us per tick" % (best * 1e6))


if __name__ == "__main__":
    main()
