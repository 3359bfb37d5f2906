"""examples/python_planner.py, and dynav.Env with and without gymnasium."""
import importlib.util
import os
import subprocess
import sys

import numpy as np
import pytest

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLE = os.path.join(ROOT, "examples", "python_planner.py")
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")


def load_example():
    spec = importlib.util.spec_from_file_location("python_planner", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_example_planner_through_run_equals_stepping_by_hand():
    world = dynav.load_world(TABLE1)
    planner = load_example().lookahead
    rows = dynav.run(world, planner, runs=3)
    for run, row in enumerate(rows):
        sim = dynav.Simulation(world, run=run)
        while True:
            move = planner(sim)
            assert max(abs(move[0]), abs(move[1])) <= sim.max_speed
            x, y = sim.robot_cell
            # The move ends on a cell the grid leaves free, or waits.
            assert move == (0, 0) or not sim.grid[y + move[1], x + move[0]]
            if sim.step(move) != "running":
                break
        assert row["planner"] == "lookahead"  # the callable's name
        assert sim.record == dict(row, planner="A")
    assert [r["run"] for r in rows] == [0, 1, 2]


def test_the_example_runs_as_a_script():
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(dynav.__file__)))
    out = subprocess.run([sys.executable, EXAMPLE, TABLE1, "2"], check=True, capture_output=True,
                         text=True, cwd=ROOT, env=env).stdout
    counts = dict(line.split(": ") for line in out.split("\n") if line)
    assert sorted(counts) == ["crashed", "reached", "timeout"]
    assert sum(int(n) for n in counts.values()) == 2


GYMNASIUM = importlib.util.find_spec("gymnasium") is not None


@pytest.mark.skipif(GYMNASIUM, reason="gymnasium is importable: the subclass test runs instead")
def test_env_without_gymnasium_has_the_spaces_and_methods_of_one():
    assert dynav.Env.__mro__[-1] is object and "gymnasium" not in str(dynav.Env.__mro__)
    env = dynav.Env(dynav.load_world(TABLE1))
    assert isinstance(env.observation_space, dynav.spaces.Dict)
    assert isinstance(env.action_space, dynav.spaces.MultiDiscrete)
    assert set(env.observation_space.keys()) == {"robot", "goal", "obstacles", "grid"}
    for name in ("reset", "step", "render", "close", "np_random", "metadata", "unwrapped"):
        assert hasattr(env, name), name
    obs, info = env.reset(seed=1)
    assert info == {"run": 1, "outcome": "running"}
    assert env.observation_space.contains(obs)
    assert obs["grid"].shape == (100, 100) and obs["robot"].dtype == np.int64


@pytest.mark.skipif(not GYMNASIUM, reason="gymnasium is not importable (Debian 12 has no package)")
def test_env_subclasses_gymnasium_env_when_importable():
    import gymnasium
    assert issubclass(dynav.Env, gymnasium.Env)
    env = dynav.Env(dynav.load_world(TABLE1))
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    assert env.action_space.contains(np.array([1, -1]))
    obs, reward, terminated, truncated, info = env.step(np.array([1, 1]))
    assert info["run"] == 0 and not truncated
