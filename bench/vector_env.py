"""Environment steps per second of dynav.VectorEnv with a random policy, and
a single dynav.Env.step against a C++ tick, side by side in one invocation
(the machine is shared: compare within one run, not across runs).

    PYTHONPATH=build/python /usr/bin/python3 bench/vector_env.py [SECONDS] [NUM_ENVS] [REPEATS]

VectorEnv: NUM_ENVS (default 64) Table I environments, actions drawn from
its action_space (uniform over the 9 moves; 64 batches drawn ahead so that
numpy's sampling is not timed), autoreset on. Reported as wall-clock env
steps/s for 1 thread and for the default pool, and as CPU time per env step,
which a loaded machine inflates less.

Env.step against a C++ tick: the same 20,000 random moves played through
Env.step (a new run whenever one ends, via reset) and in C++ alone through
Simulation::Step (dynav._core.bench_ticks), process CPU time per tick,
alternated REPEATS times (default 3); medians.
"""
import os
import statistics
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
    cpu, start = time.process_time(), time.perf_counter()
    while time.perf_counter() - start < seconds:
        venv.step(batch[k % 64])
        k += 1
        steps += num_envs
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    return steps / wall, cpu / steps, venv.threads


def random_moves(steps):
    rng = np.random.default_rng(0)
    return [tuple(int(v) for v in m) for m in rng.integers(-1, 2, size=(steps, 2))]


def env_step_cost(world, moves):
    env = dynav.Env(world)
    env.reset(seed=0)
    start = time.process_time()
    for move in moves:
        _, _, terminated, truncated, _ = env.step(move)
        if terminated or truncated:
            env.reset()
    return (time.process_time() - start) / len(moves)


def main():
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 5.0
    num_envs = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    world = dynav.load_world(TABLE1)
    print("VectorEnv, %d Table I envs, random policy, %.0f s each:" % (num_envs, seconds))
    for threads in (1, None):
        rate, cpu, used = vector_rate(world, num_envs, threads, seconds)
        print("  %d thread(s): %9.0f env steps/s wall, %.2f us CPU per env step" % (used, rate, cpu * 1e6))
    moves = random_moves(20000)
    env_us, cpp_us = [], []
    for _ in range(repeats):
        env_us.append(env_step_cost(world, moves) * 1e6)
        cpp_us.append(dynav._core.bench_ticks(world, moves) * 1e6)
    e, c = statistics.median(env_us), statistics.median(cpp_us)
    print("Env.step %.2f us, C++ tick %.2f us (CPU, medians of %d): Env.step / C++ tick = %.2fx"
          % (e, c, repeats, e / c))


if __name__ == "__main__":
    main()
