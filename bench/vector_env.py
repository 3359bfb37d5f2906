"""Environment steps per second of dynav.VectorEnv with a random policy, and
a single dynav.Env.step against a C++ tick, side by side in one invocation
(the machine is shared: compare within a run, not across runs).

    PYTHONPATH=build/python /usr/bin/python3 bench/vector_env.py [SECONDS] [NUM_ENVS]

VectorEnv: NUM_ENVS (default 64) Table I environments, actions drawn from
its action_space (uniform over the moves), autoreset on; wall time over
SECONDS (default 5) for 1 thread and for the default pool. Env.step: the
same random policy, one env, process CPU time per step; the C++ tick is the
same loop through VectorSim with the policy in C++... there is none, so the
reference is Simulation.step's tick with a C++-side trivial policy: tick_bench's
BM_TowardGoalTick/0 when build/bench/tick_bench exists, else Simulation.step
driven from Python with the moves drawn beforehand.
"""
import json
import os
import subprocess
import sys
import time

import numpy as np

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")


def vector_rate(world, num_envs, threads, seconds):
    venv = dynav.VectorEnv(world, num_envs, threads=threads)
    venv.reset(seed=0)
    venv.action_space.seed(0)
    batch = [venv.action_space.sample() for _ in range(64)]  # drawn ahead: time the env, not numpy
    steps, k = 0, 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        venv.step(batch[k % 64])
        k += 1
        steps += num_envs
    return steps / (time.perf_counter() - start), venv.threads


def env_step_cost(world, steps):
    env = dynav.Env(world)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    moves = [tuple(int(v) for v in m) for m in rng.integers(-1, 2, size=(steps, 2))]
    start = time.process_time()
    for move in moves:
        _, _, terminated, truncated, _ = env.step(move)
        if terminated or truncated:
            env.reset()
    return (time.process_time() - start) / steps


def simulation_step_cost(world, steps):
    """Simulation.step alone with the same moves: the C++ tick plus one call."""
    rng = np.random.default_rng(0)
    moves = [tuple(int(v) for v in m) for m in rng.integers(-1, 2, size=(steps, 2))]
    run = 0
    sim = dynav.Simulation(world, run=run)
    start = time.process_time()
    for move in moves:
        if sim.step(move) != "running":
            run += 1
            sim = dynav.Simulation(world, run=run)
    return (time.process_time() - start) / steps


def cpp_tick(tick_bench):
    out = subprocess.run([tick_bench, "--benchmark_filter=^BM_TowardGoalTick/0$", "--benchmark_format=json",
                          "--benchmark_min_time=0.5"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["benchmarks"][0]["per_tick"]


def main():
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 5.0
    num_envs = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    world = dynav.load_world(TABLE1)
    print("VectorEnv, %d Table I envs, random policy, %.0f s each:" % (num_envs, seconds))
    for threads in (1, None):
        rate, used = vector_rate(world, num_envs, threads, seconds)
        print("  %d thread(s): %9.0f env steps/s" % (used, rate))
    steps = 20000
    env_us = env_step_cost(world, steps) * 1e6
    sim_us = simulation_step_cost(world, steps) * 1e6
    print("Env.step (random policy): %.1f us CPU; Simulation.step, same moves: %.1f us" % (env_us, sim_us))
    tick_bench = os.path.join(ROOT, "build", "bench", "tick_bench")
    if os.path.exists(tick_bench):
        cpp_us = cpp_tick(tick_bench) * 1e6
        print("C++ tick (tick_bench BM_TowardGoalTick/0): %.1f us; Env.step / C++ tick = %.2fx"
              % (cpp_us, env_us / cpp_us))


if __name__ == "__main__":
    main()
