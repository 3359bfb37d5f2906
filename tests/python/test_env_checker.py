"""The checks of gymnasium's environment checker (gymnasium.utils.env_checker
.check_env and its passive checker), written out here because Debian 12 has
no gymnasium: on dynav.Env, and the same checks batched on dynav.VectorEnv.
Where gymnasium is importable its own check_env runs too."""
import importlib.util
import inspect
import os

import numpy as np
import pytest

import dynav
from dynav import spaces

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")
# The same checks for each robot model: the grid's MultiDiscrete action and
# the continuous robots' Box (tests/python/test_continuous_env.py).
WORLDS = [TABLE1] + [os.path.join(ROOT, "worlds", "kinematics", "table1-%s.yaml" % m) for m in ("holonomic", "unicycle")]


@pytest.fixture(scope="module", params=WORLDS, ids=["grid", "holonomic", "unicycle"])
def world(request):
    return dynav.load_world(request.param)


def data_equivalence(a, b):
    """gymnasium.utils.env_checker.data_equivalence: same types, keys, dtypes and values."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(data_equivalence(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(data_equivalence(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        if a.dtype == object:
            return a.shape == b.shape and all(data_equivalence(x, y) for x, y in zip(a.flat, b.flat))
        return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b, equal_nan=True)
    return a == b


def deep_copy(x):
    if isinstance(x, dict):
        return {k: deep_copy(v) for k, v in x.items()}
    return x.copy() if isinstance(x, np.ndarray) else x


def check_obs(obs, space, where):
    """The passive checker's check_obs: a dict of arrays of the space's dtypes and shapes, inside it."""
    assert isinstance(obs, dict) and obs.keys() == space.spaces.keys(), where
    for key, sub in space.spaces.items():
        assert isinstance(obs[key], np.ndarray), (where, key)
        assert obs[key].dtype == sub.dtype and obs[key].shape == sub.shape, (where, key)
    assert space.contains(obs), where


def test_env_passes_the_env_checker(world):
    env = dynav.Env(world)
    # check_env: spaces are Spaces; Box bounds are finite where they must be.
    assert isinstance(env.observation_space, spaces.Space) and isinstance(env.action_space, spaces.Space)
    assert isinstance(env.observation_space, spaces.Dict)
    # check_reset_seed / check_reset_options: reset takes keyword seed and options.
    params = inspect.signature(env.reset).parameters
    assert "seed" in params and params["seed"].default is None
    assert "options" in params and params["options"].default is None
    # reset returns (obs, info dict) and the obs is in the space.
    obs1, info = env.reset(seed=123)
    assert isinstance(info, dict)
    check_obs(obs1, env.observation_space, "reset")
    rng_state = env.np_random.bit_generator.state
    seed_123 = env.np_random.random()
    obs2, _ = env.reset(seed=123)
    assert data_equivalence(obs1, obs2), "reset(seed=123) twice gives one observation"
    assert env.np_random.random() == seed_123, "reset(seed) seeds np_random"
    # reset() without a seed does not reseed np_random.
    env.reset(seed=123)
    state = env.np_random.bit_generator.state
    env.reset()
    assert env.np_random.bit_generator.state == state
    assert rng_state["state"] == state["state"]
    env.reset(options={"run": 5})
    # check_step_determinism: two seeded envs, the same actions, the same steps.
    env.action_space.seed(7)
    other = dynav.Env(world)
    obs_a, _ = env.reset(seed=11)
    obs_b, _ = other.reset(seed=11)
    assert data_equivalence(obs_a, obs_b)
    previous = None
    for _ in range(40):
        action = env.action_space.sample()
        kept = action.copy()
        step_a = env.step(action)
        assert np.array_equal(action, kept), "step must not change the action"
        snapshot = deep_copy(step_a)
        step_b = other.step(action)
        assert data_equivalence(step_a, step_b)
        # env_step_passive_checker: the 5-tuple's types.
        obs, reward, terminated, truncated, info = step_a
        check_obs(obs, env.observation_space, "step")
        assert isinstance(reward, float) and np.isfinite(reward)
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        assert isinstance(info, dict)
        # No mutation of returned arrays by later steps (checked one step on).
        if previous is not None:
            assert data_equivalence(*previous)
        previous = (step_a, snapshot)
        if terminated or truncated:
            break
    # Returned arrays are not the env's memory: a later step leaves them alone.
    obs_a, _ = env.reset(seed=3)
    kept = deep_copy(obs_a)
    for _ in range(5):
        if any(env.step(env.action_space.sample())[2:4]):
            break
    assert data_equivalence(obs_a, kept)
    # check_env's render and close checks.
    assert env.render() is None  # render_mode None (tests/python/test_render.py: "rgb_array")
    assert "render_modes" in env.metadata
    env.close()


def test_env_spaces_describe_every_observation_of_long_episodes(world):
    env = dynav.Env(world)
    env.action_space.seed(0)
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        done = False
        while not done:
            assert env.observation_space.contains(obs)
            obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
            done = terminated or truncated
        assert env.observation_space.contains(obs)


def test_vector_env_passes_the_same_checks_batched(world):
    n = 6
    venv = dynav.VectorEnv(world, n)
    assert venv.num_envs == n
    assert isinstance(venv.single_observation_space, spaces.Dict)
    assert venv.observation_space["grid"].shape == (n, 100, 100)
    assert venv.action_space.shape == (n, 2)
    obs1, info = venv.reset(seed=123)
    check_obs(obs1, venv.observation_space, "reset")
    assert list(info["run"]) == list(range(123, 123 + n)) and info["_run"].all()
    obs2, _ = venv.reset(seed=123)
    assert data_equivalence(obs1, obs2)
    other = dynav.VectorEnv(world, n, threads=2)
    venv.reset(seed=9)
    other.reset(seed=9)
    venv.action_space.seed(1)
    for _ in range(60):
        actions = venv.action_space.sample()
        a = venv.step(actions)
        snapshot = deep_copy(a)
        b = other.step(actions)
        assert data_equivalence(a, b), "same seed and actions, any thread count: same steps"
        obs, reward, terminated, truncated, info = a
        check_obs(obs, venv.observation_space, "step")
        assert reward.dtype == np.float64 and reward.shape == (n,)
        assert terminated.dtype == bool and truncated.dtype == bool and terminated.shape == (n,)
        assert isinstance(info, dict) and all(info["_" + k].shape == (n,) for k in info if not k.startswith("_"))
        venv.step(actions)
        other.step(actions)
        assert data_equivalence(a, snapshot), "a later step leaves returned arrays alone"
    venv.close()


@pytest.mark.skipif(importlib.util.find_spec("gymnasium") is None, reason="gymnasium is not importable")
def test_gymnasiums_own_checker(world):
    from gymnasium.utils.env_checker import check_env
    check_env(dynav.Env(world), skip_render_check=True)
