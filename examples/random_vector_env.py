"""A random policy on dynav.VectorEnv, printing environment steps per second
(README, "Python"). Trains nothing.

    PYTHONPATH=build/python /usr/bin/python3 examples/random_vector_env.py [WORLD] [NUM_ENVS] [STEPS]
"""
import sys
import time

import dynav

world = dynav.load_world(sys.argv[1] if len(sys.argv) > 1 else "worlds/paper/table1-sparse.yaml")
num_envs = int(sys.argv[2]) if len(sys.argv) > 2 else 64
steps = int(sys.argv[3]) if len(sys.argv) > 3 else 500

envs = dynav.VectorEnv(world, num_envs)
obs, info = envs.reset(seed=0)
envs.action_space.seed(0)
episodes = 0
start = time.perf_counter()
for _ in range(steps):
    obs, reward, terminated, truncated, info = envs.step(envs.action_space.sample())
    episodes += int((terminated | truncated).sum())  # each starts its next run on the next step
elapsed = time.perf_counter() - start
print("%d envs on %d threads: %d env steps in %.2f s = %.0f steps/s, %d episodes ended"
      % (num_envs, envs.threads, num_envs * steps, elapsed, num_envs * steps / elapsed, episodes))
