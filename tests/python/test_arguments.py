"""Every entry point checks its arguments (issue 27's list): a TypeError or
ValueError saying what was given and what is expected, never a crash, a
silent truncation or pybind11's generic cast message."""
import os

import numpy as np
import pytest

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")


@pytest.fixture(scope="module")
def world():
    return dynav.load_world(TABLE1)


def no_cast_message(caught):
    assert "Unable to cast" not in str(caught.value) and "PYBIND11" not in str(caught.value)


@pytest.mark.parametrize("call", [lambda: dynav.Simulation(None), lambda: dynav.run(None, "A"),
                                  lambda: dynav.Env(None), lambda: dynav.VectorEnv(None, 2)])
def test_none_for_a_world_is_a_type_error_naming_it(call):
    with pytest.raises(TypeError, match=r"world must be a dynav.World.*None \(NoneType\)") as caught:
        call()
    no_cast_message(caught)


@pytest.mark.parametrize("move, error", [
    (1.0, TypeError), (float("nan"), TypeError), (None, TypeError), ((1, 1, 1), TypeError),
    ("11", TypeError), (np.array([1, 1, 1]), TypeError), ((1.7, 0.2), ValueError),
    ((float("nan"), 0), ValueError), ((2, 0), ValueError), ((0, -2), ValueError),
    ((True, 0), TypeError), ((2**70, 0), ValueError), ({"a": 1, "b": 2}, TypeError)])
def test_a_bad_move_is_refused_alike_by_simulation_and_env(world, move, error):
    sim = dynav.Simulation(world, run=0)
    with pytest.raises(error) as caught:
        sim.step(move)
    no_cast_message(caught)
    assert sim.tick == 0  # nothing was played
    env = dynav.Env(world)
    env.reset(seed=0)
    with pytest.raises(error):
        env.step(move)


@pytest.mark.parametrize("move", [(1, 1), [1, 0], np.array([1, 1]), np.array([1.0, -1.0]), (1.0, 0.0),
                                  (np.int32(1), np.uint8(0))])
def test_integral_moves_of_any_numeric_type_play_the_same_tick(world, move):
    sim = dynav.Simulation(world, run=0)
    assert sim.step(move) == "running"
    assert sim.robot_cell == (1 + int(move[0]), 1 + int(move[1]))


def test_a_planner_returning_a_bad_move_names_the_run_and_tick(world):
    def lazy(sim):
        return None if sim.tick == 3 else (1, 1)
    with pytest.raises(TypeError, match=r"planner 'lazy' at run 0, tick 3: expected a move \(vx, vy\)"):
        dynav.run(world, lazy, runs=1)
    with pytest.raises(TypeError, match="at run 0, tick 0"):
        dynav.run(world, lambda sim: (1, 1, 1), runs=1)


@pytest.mark.parametrize("runs", [-1, 0, 1000001, 2.5, "3", True])
def test_run_refuses_runs_the_command_line_refuses(world, runs):
    with pytest.raises((TypeError, ValueError), match="runs"):
        dynav.run(world, "A", runs=runs)


@pytest.mark.parametrize("jobs", [0, -1, 1000, 1.0])
def test_run_refuses_jobs_the_command_line_refuses(world, jobs):
    with pytest.raises((TypeError, ValueError), match="jobs"):
        dynav.run(world, "A", runs=1, jobs=jobs)


def test_run_defaults_to_the_worlds_runs_and_names_callables(world):
    rows = dynav.run(world, "A")
    assert len(rows) == world.runs == 20
    class Policy:
        def __call__(self, sim):
            return (1, 1)
    assert {r["planner"] for r in dynav.run(world, Policy(), runs=2)} == {"Policy"}
    with pytest.raises(ValueError, match="planner 'Z' is not a planner of world"):
        dynav.run(world, "Z", runs=1)
    with pytest.raises(TypeError, match="planner must be"):
        dynav.run(world, 3, runs=1)


@pytest.mark.parametrize("run", [-1, 2.7, "1", None])
def test_a_run_index_must_be_a_non_negative_integer(world, run):
    with pytest.raises((TypeError, ValueError), match="run"):
        dynav.Simulation(world, run=run)


@pytest.mark.parametrize("seed", [2.7, -1, "2"])
def test_env_reset_refuses_a_seed_that_is_no_run(world, seed):
    env = dynav.Env(world)
    with pytest.raises((TypeError, ValueError), match="seed"):
        env.reset(seed=seed)


def test_step_before_reset_and_after_the_end_say_so(world):
    env = dynav.Env(world)
    with pytest.raises(dynav.ResetNeeded, match="reset"):
        env.step((1, 1))
    venv = dynav.VectorEnv(world, 2)
    with pytest.raises(dynav.ResetNeeded, match="reset"):
        venv.step(np.zeros((2, 2), dtype=np.int64))
    env.reset(seed=0)
    terminated = truncated = False
    while not (terminated or truncated):
        _, _, terminated, truncated, _ = env.step((1, 1))
    with pytest.raises(dynav.ResetNeeded, match="ended"):
        env.step((1, 1))


@pytest.mark.parametrize("actions, error", [
    (None, TypeError), (np.zeros((3, 2), dtype=np.int64), ValueError), (np.zeros(4), ValueError),
    (np.full((2, 2), 0.5), ValueError), (np.full((2, 2), 2), ValueError), (np.full((2, 2), 2**40), ValueError),
    (np.full((2, 2), 2**63, dtype=np.uint64), ValueError), (np.array([["a", "b"], ["c", "d"]]), TypeError),
    (np.zeros((2, 2), dtype=bool), TypeError)])
def test_vector_env_checks_its_batch_of_actions(world, actions, error):
    venv = dynav.VectorEnv(world, 2)
    venv.reset(seed=0)
    with pytest.raises(error) as caught:
        venv.step(actions)
    no_cast_message(caught)


@pytest.mark.parametrize("kwargs", [dict(num_envs=0), dict(num_envs=-3), dict(num_envs=2.0),
                                    dict(num_envs=2, threads=0), dict(num_envs=2, planner=7)])
def test_vector_env_checks_its_size(world, kwargs):
    with pytest.raises((TypeError, ValueError)):
        dynav.VectorEnv(world, **kwargs)
