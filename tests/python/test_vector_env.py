"""dynav.VectorEnv: each env plays what dynav.Env plays with the same run and
actions, autoreset follows Gymnasium's next-step mode, and the worker pool
changes no result."""
import os

import numpy as np
import pytest

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")


@pytest.fixture(scope="module")
def world():
    return dynav.load_world(TABLE1)


def random_actions(steps, n, seed):
    return np.random.default_rng(seed).integers(-1, 2, size=(steps, n, 2))


def test_each_env_plays_what_env_plays_and_autoresets_on_the_next_step(world):
    n, steps = 4, 120
    actions = random_actions(steps, n, 0)
    venv = dynav.VectorEnv(world, n, reward=dynav.Reward(progress=0.1))
    obs, info = venv.reset(seed=10)
    singles = [dynav.Env(world, reward=dynav.Reward(progress=0.1)) for _ in range(n)]
    expected_obs = [env.reset(seed=10 + i)[0] for i, env in enumerate(singles)]
    ended = [False] * n
    next_run = 10 + n
    episodes = 0
    for t in range(steps):
        obs, reward, terminated, truncated, info = venv.step(actions[t])
        for i, env in enumerate(singles):
            if ended[i]:
                # Next-step autoreset: the action is ignored, the next run starts.
                want, _ = env.reset(seed=next_run)
                assert info["run"][i] == next_run
                next_run += 1
                assert reward[i] == 0.0 and not terminated[i] and not truncated[i]
                ended[i] = False
            else:
                want, r, te, tr, inf = env.step(tuple(actions[t, i]))
                assert (reward[i], terminated[i], truncated[i]) == (r, te, tr)
                if te or tr:
                    assert info["_record"][i] and info["record"][i] == inf["record"]
                    assert info["outcome"][i] == inf["outcome"]
                    ended[i] = True
                    episodes += 1
                elif "_record" in info:
                    assert not info["_record"][i] and info["record"][i] is None
            for key in want:
                assert np.array_equal(obs[key][i], want[key]), (t, i, key)
    assert episodes >= n  # random moves crash at the walls: several episodes each


def test_the_worker_pool_changes_no_result(world):
    n, steps = 40, 50
    actions = random_actions(steps, n, 1)
    results = []
    for threads in (1, 2, 3):
        venv = dynav.VectorEnv(world, n, threads=threads)
        assert venv.threads == threads
        venv.reset(seed=0)
        trace = [venv.step(a) for a in actions]
        results.append([(o["robot"].copy(), o["obstacles"].copy(), r, te, tr, i["run"]) for o, r, te, tr, i in trace])
    for other in results[1:]:
        for a, b in zip(results[0], other):
            assert all(np.array_equal(x, y) for x, y in zip(a, b))


def test_reset_hands_out_runs_in_env_order(world):
    venv = dynav.VectorEnv(world, 3)
    assert list(venv.reset()[1]["run"]) == [0, 1, 2]
    assert list(venv.reset()[1]["run"]) == [3, 4, 5]
    assert list(venv.reset(seed=[7, 2, 9])[1]["run"]) == [7, 2, 9]
    assert list(venv.reset(options={"runs": [1, 1, 1]})[1]["run"]) == [1, 1, 1]
    with pytest.raises(TypeError):
        venv.reset(seed=[1, 2])
    with pytest.raises(ValueError):
        venv.reset(options={"episodes": 3})


def test_a_vector_episode_record_is_the_simulations(world):
    venv = dynav.VectorEnv(world, 2)
    venv.reset(seed=0)
    moves = np.ones((2, 2), dtype=np.int64)
    records = {}
    while len(records) < 2:
        _, _, _, _, info = venv.step(moves)
        for i in np.flatnonzero(info.get("_record", np.zeros(2, bool))):
            records.setdefault(int(i), info["record"][i])
    for i in (0, 1):
        sim = dynav.Simulation(world, run=i)
        while sim.step((1, 1)) == "running":
            pass
        assert records[i] == sim.record
