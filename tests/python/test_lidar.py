"""A lidar's scan in the observation (docs/EMBEDDING.md): Env, VectorEnv and
Simulation hand out `beams` ranges, and observation_space holds them."""
import numpy as np

import dynav

LIDAR_WORLD = """name: lidar-py
seed: 4
max_ticks: 60
arena: {width: 40, height: 40}
robot: {start: [2, 2], goal: [37, 37], sensor: {type: lidar, beams: 90, fov: 270, range: 12, latency: 1}}
obstacles: {count: 6, radius: 1.0, max_speed: 0.5}
planners: {A: {type: astar}}
"""


def lidar_world(tmp_path, text=LIDAR_WORLD):
    path = tmp_path / "lidar.yaml"
    path.write_text(text)
    return dynav.load_world(str(path))


def test_env_observation_has_the_scan_and_the_space_holds_it(tmp_path):
    env = dynav.Env(lidar_world(tmp_path))
    assert env.observation_space["scan"].shape == (90,)
    assert float(env.observation_space["scan"].high.max()) == 12.0
    obs, _ = env.reset(seed=0)
    # Latency 1: the first tick has no reading yet, every beam reads the range.
    assert obs["scan"].shape == (90,) and np.all(obs["scan"] == 12.0)
    seen_short = False
    for _ in range(20):
        assert env.observation_space.contains(obs)
        obs, _, terminated, truncated, _ = env.step((1, 1))
        seen_short = seen_short or bool(np.any(obs["scan"] < 12.0))
        if terminated or truncated:
            break
    assert seen_short  # the border or an obstacle came within range


def test_a_disk_sensor_has_no_scan(tmp_path):
    env = dynav.Env(lidar_world(tmp_path, LIDAR_WORLD.replace("type: lidar, beams: 90, fov: 270, range: 12", "radius: 12")))
    obs, _ = env.reset(seed=0)
    assert "scan" not in obs and "scan" not in env.observation_space.spaces


def test_vector_env_batches_the_scan_and_simulation_matches(tmp_path):
    world = lidar_world(tmp_path)
    venv = dynav.VectorEnv(world, num_envs=3)
    obs, _ = venv.reset(seed=5)
    assert obs["scan"].shape == (3, 90)
    obs, *_ = venv.step(np.ones((3, 2), dtype=np.int64))
    assert venv.observation_space.contains(obs)
    sim = dynav.Simulation(world, run=0)
    assert sim.scan.shape == (0,)  # latency 1: nothing yet
    sim.step((1, 1))
    assert sim.scan.shape == (90,) and np.all((sim.scan >= 0) & (sim.scan <= 12.0))
