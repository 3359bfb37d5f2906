"""dynav.Env and dynav.VectorEnv with a continuous robot (docs/EMBEDDING.md,
"Env"): the action space is the model's command, a Box; every action in it
plays the reachable command nearest it, which keeps the world file's limits;
a planner's own commands (already reachable) play unchanged, so an Env
driven by Simulation.plan reproduces dynav.run's record."""
import math
import os

import numpy as np
import pytest

import dynav
from dynav import spaces

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
KINEMATICS = os.path.join(ROOT, "worlds", "kinematics")
KEYS = ("outcome", "iterations", "moves", "ticks", "distance", "min_clearance", "crash_time", "mean_abs_jerk",
        "angular_effort")
TOLERANCE = 1e-9  # the limits' own rounding allowance (Simulation::CommandProblem)


def world(model, table="table1"):
    return dynav.load_world(os.path.join(KINEMATICS, "%s-%s.yaml" % (table, model)))


def limits(w):
    return w.robot["kinematics"]


@pytest.mark.parametrize("model", ["holonomic", "unicycle"])
def test_the_spaces_follow_the_model(model):
    w = world(model)
    k = limits(w)
    env = dynav.Env(w)
    assert w.robot["model"] == model
    high = [k["max_speed"], k["max_omega"] if model == "unicycle" else k["max_speed"]]
    assert isinstance(env.action_space, spaces.Box) and env.action_space.dtype == np.float64
    assert env.action_space.shape == (2,)
    assert np.array_equal(env.action_space.high, high) and np.array_equal(env.action_space.low, np.negative(high))
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"robot", "goal", "obstacles", "grid", "pose", "command"}
    assert obs["pose"].dtype == np.float64 and obs["pose"].shape == (3,)
    assert np.array_equal(obs["command"], [0.0, 0.0])  # standing at the start
    start = w.robot["start"]
    assert obs["pose"][0] == start[0] + 0.5 and obs["pose"][1] == start[1] + 0.5
    if model == "unicycle":  # pointing at the goal (robot.heading's default)
        goal = w.robot["goal"]
        assert obs["pose"][2] == pytest.approx(math.atan2(goal[1] - start[1], goal[0] - start[0]))
    assert env.observation_space.contains(obs)
    venv = dynav.VectorEnv(w, 3)
    assert venv.action_space.shape == (3, 2) and isinstance(venv.action_space, spaces.Box)
    assert venv.single_action_space == env.action_space


def within(change, limit):
    return change <= limit * (1 + TOLERANCE) + 1e-12


@pytest.mark.parametrize("model", ["holonomic", "unicycle"])
def test_every_action_of_the_space_plays_a_command_within_the_limits(model):
    """Random actions from the whole box (most are out of the dynamic
    window): never an error, never an invalid run, and the played commands
    keep every limit of the world file against the one before."""
    w = world(model)
    k = limits(w)
    env = dynav.Env(w)
    env.action_space.seed(5)
    played = 0
    for seed in range(4):
        obs, _ = env.reset(seed=seed)
        done = False
        while not done:
            before = obs["command"].copy()
            action = env.action_space.sample()
            obs, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
            assert info["outcome"] != "invalid"
            if info["outcome"] == "crashed":
                break  # a crashed tick does not move the robot
            command = obs["command"]
            assert env.observation_space.contains(obs)
            if model == "holonomic":
                assert within(np.hypot(*command), k["max_speed"])
                assert within(np.hypot(*(command - before)), k["max_accel"])
            else:
                assert within(abs(command[0]), k["max_speed"]) and within(abs(command[1]), k["max_omega"])
                assert within(abs(command[0] - before[0]), k["max_accel"])
                assert within(abs(command[1] - before[1]), k["max_alpha"])
            played += 1
    assert played > 40


@pytest.mark.parametrize("model", ["holonomic", "unicycle"])
def test_an_action_inside_the_dynamic_window_is_played_as_it_is(model):
    w = world(model)
    k = limits(w)
    env = dynav.Env(w)
    obs, _ = env.reset(seed=1)
    # Half the acceleration limit from standing: reachable, within max_speed.
    a = 0.5 * k["max_accel"]
    action = np.array([a * 0.6, a * 0.8]) if model == "holonomic" else np.array([a, 0.5 * k["max_alpha"]])
    obs, *_ = env.step(action)
    assert np.array_equal(obs["command"], action)
    # Asked for the top speed at once: one max_accel towards it.
    wanted = np.array([k["max_speed"], 0.0])
    obs, *_ = env.step(wanted)
    if model == "holonomic":
        assert np.hypot(*(obs["command"] - action)) == pytest.approx(k["max_accel"])
        assert obs["command"][0] > action[0]
    else:
        assert obs["command"][0] == pytest.approx(a + k["max_accel"])
        assert obs["command"][1] == pytest.approx(0.0)


@pytest.mark.parametrize("model", ["holonomic", "unicycle"])
def test_actions_outside_the_space_raise_and_play_nothing(model):
    w = world(model)
    env = dynav.Env(w)
    env.reset(seed=0)
    high = env.action_space.high
    for bad in [(high[0] * 1.01, 0.0), (0.0, -high[1] * 1.5), (math.nan, 0.0), (0.0, math.inf)]:
        with pytest.raises(ValueError, match="outside the action space|finite"):
            env.step(bad)
    for bad in [None, "fast", (0.1,), (0.1, 0.2, 0.3)]:
        with pytest.raises((TypeError, ValueError)):
            env.step(bad)
    obs, *_ = env.step((0.0, 0.0))  # the env still plays its first tick
    assert np.array_equal(obs["command"], [0.0, 0.0])
    venv = dynav.VectorEnv(w, 2)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=r"actions\[1\]"):
        venv.step(np.array([[0.0, 0.0], [high[0] * 2, 0.0]]))
    with pytest.raises(TypeError):
        venv.step(np.array([[True, False], [False, True]]))


@pytest.mark.parametrize("model,planner,run", [("unicycle", "A", 0), ("unicycle", "dwa", 3), ("holonomic", "B", 1),
                                               ("holonomic", "dwa", 2)])
def test_an_env_driven_by_the_planners_commands_is_the_planners_run(model, planner, run):
    w = world(model)
    expected = dynav.run(w, planner, runs=run + 1, jobs=1)[run]
    sim = dynav.Simulation(w, run=run, planner=planner)
    env = dynav.Env(w, planner=planner)
    obs, _ = env.reset(seed=run)
    done = False
    while not done:
        command = sim.plan()["command"]
        sim.step(command)
        obs, _, terminated, truncated, info = env.step(command)
        if info["outcome"] != "crashed":  # a crashing tick leaves the robot as it was
            assert np.array_equal(obs["command"], command), "a reachable command is played as it is"
        assert tuple(obs["pose"]) == sim.pose
        done = terminated or truncated
    for key in KEYS:
        assert info["record"][key] == expected[key], key


@pytest.mark.parametrize("model", ["holonomic", "unicycle"])
def test_each_vector_env_plays_what_env_plays(model):
    w = world(model, "table4")
    n, steps = 3, 150
    venv = dynav.VectorEnv(w, n, threads=2)
    obs, _ = venv.reset(seed=20)
    singles = [dynav.Env(w) for _ in range(n)]
    for i, env in enumerate(singles):
        env.reset(seed=20 + i)
    venv.action_space.seed(2)
    ended = [False] * n
    for t in range(steps):
        actions = venv.action_space.sample()
        obs, reward, terminated, truncated, info = venv.step(actions)
        for i, env in enumerate(singles):
            if ended[i]:
                want, _ = env.reset(seed=int(info["run"][i]))
                ended[i] = False
            else:
                want, r, te, tr, _ = env.step(actions[i])
                assert (reward[i], terminated[i], truncated[i]) == (r, te, tr)
                ended[i] = te or tr
            for key in want:
                assert np.array_equal(obs[key][i], want[key]), (t, i, key)
