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
alternated REPEATS times (default 3); medians. Then the C++ core of
VectorEnv alone (VectorSim.step, one thread) for 1, 4, 16 and 64 envs,
alternated with the C++ tick: what stepping a batch and filling its
observations adds to the tick.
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


def core_cost(world, n, moves_total, rng):
    """CPU per env step of the C++ core alone (VectorSim.step, one thread):
    what the vector step adds to the tick, without VectorEnv's Python."""
    core = dynav._core.VectorSim(world, n, threads=1)
    core.reset(list(range(n)))
    batches = [rng.integers(-1, 2, size=(n, 2)) for _ in range(64)]
    steps = moves_total // n
    start = time.process_time()
    for k in range(steps):
        core.step(batches[k % 64])
    return (time.process_time() - start) / (steps * n)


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
    rng = np.random.default_rng(0)
    sizes = (1, 4, 16, 64)
    core = {n: [] for n in sizes}
    cpp = []
    for _ in range(repeats):
        cpp.append(dynav._core.bench_ticks(world, moves) * 1e6)
        for n in sizes:
            core[n].append(core_cost(world, n, len(moves), rng) * 1e6)
    print("VectorSim.step alone, CPU per env step (medians of %d), against a C++ tick of %.2f us:"
          % (repeats, statistics.median(cpp)))
    for n in sizes:
        print("  %2d envs: %.2f us" % (n, statistics.median(core[n])))


if __name__ == "__main__":
    main()
