"""A tick stepped from Python against the same tick stepped from C++, side by
side: Table I, runs 0-19, each with a trivial policy, timed per tick (process
CPU time, Simulation construction included on both sides).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_tick.py [REPEATS] [TICK_BENCH]

Policies: "diagonal", one step toward the goal every tick; "grid", the same
step unless sim.grid blocks its cell (then wait), which also builds the grid
array every tick. The C++ side is tick_bench's BM_TowardGoalTick/0 and /1
(TICK_BENCH, default build/bench/tick_bench): the same policies as a C++
Planner through the Simulation API, run by this script between the Python
repetitions with the same environment. It prints the medians and the ratio;
docs/PERFORMANCE.md has the figures.

glibc gives the top of the heap back to the kernel when a run's Simulation
is freed, and the next run faults it in again; a fresh C++ process pays
that on every run while the Python process, whose own objects sit above,
mostly does not. MALLOC_TRIM_THRESHOLD_=1073741824 in the environment
keeps the heap on both sides, which compares the ticks alone.
"""
import json
import os
import statistics
import subprocess
import sys
import time

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def diagonal(sim):
    x, y = sim.robot_cell
    gx, gy = sim.goal
    return ((gx > x) - (gx < x), (gy > y) - (gy < y))


def grid(sim):
    x, y = sim.robot_cell
    gx, gy = sim.goal
    vx, vy = (gx > x) - (gx < x), (gy > y) - (gy < y)
    return (0, 0) if sim.grid[y + vy, x + vx] else (vx, vy)


POLICIES = {"diagonal": (diagonal, "BM_TowardGoalTick/0"), "grid": (grid, "BM_TowardGoalTick/1")}


def python_tick(world, policy):
    ticks = 0
    start = time.process_time()
    for run in range(20):
        sim = dynav.Simulation(world, run=run)
        while sim.step(policy(sim)) == "running":
            pass
        ticks += sim.tick
    return (time.process_time() - start) / ticks, ticks


def cpp_ticks(tick_bench):
    out = subprocess.run([tick_bench, "--benchmark_filter=^BM_TowardGoalTick/", "--benchmark_format=json",
                          "--benchmark_min_time=0.5"], check=True, capture_output=True, text=True).stdout
    return {b["name"]: b["per_tick"] for b in json.loads(out)["benchmarks"]}


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    tick_bench = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "build", "bench", "tick_bench")
    world = dynav.load_world(os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml"))
    py = {name: [] for name in POLICIES}
    cpp = {name: [] for name in POLICIES}
    for _ in range(repeats):
        for name, (policy, _) in POLICIES.items():
            per_tick, ticks = python_tick(world, policy)
            py[name].append(per_tick)
        measured = cpp_ticks(tick_bench)
        for name, (_, bench) in POLICIES.items():
            cpp[name].append(measured[bench])
    print("policy    Python us/tick  C++ us/tick  ratio  (medians of %d)" % repeats)
    for name in POLICIES:
        p, c = statistics.median(py[name]), statistics.median(cpp[name])
        print("%-9s %14.2f %12.2f %6.2fx" % (name, p * 1e6, c * 1e6, p / c))


if __name__ == "__main__":
    main()
