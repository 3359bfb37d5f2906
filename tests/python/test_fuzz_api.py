"""Property: whatever values any function or method of dynav is given, it
returns or raises TypeError, ValueError or OSError; it never crashes the
interpreter or raises anything else. DYNAV_HYPOTHESIS_EXAMPLES sets the
number of examples (10,000 by default, what CI runs)."""
import copy
import math
import os
import pathlib
import pickle

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")
EXAMPLES = int(os.environ.get("DYNAV_HYPOTHESIS_EXAMPLES", "10000"))
EXPECTED = (TypeError, ValueError, OSError)

WORLD = dynav.load_world(TABLE1)
ENV = dynav.Env(WORLD)
VENV = dynav.VectorEnv(WORLD, 3)


def toward_goal(sim):
    return (1, 1)


# Integers: the small ones every index and count meets, and the edges of
# int32, int64 and the command line's bounds (large valid counts would only
# make the test slow).
INTS = st.one_of(st.integers(-3, 6), st.sampled_from([-2**63 - 1, -2**31, 2**31 - 1, 2**31, 2**63, 2**64,
                                                      10**6 + 1, 4097, 257]))
SCALARS = st.one_of(
    st.none(), st.booleans(), INTS, st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12), st.binary(max_size=8), st.sampled_from(["A", "B", "", "rgb_array", "human", "11"]),
    st.just(WORLD), st.just(pathlib.Path(TABLE1)), st.just(pathlib.Path("/nonexistent/w.yaml")),
    st.just(object()), st.just(toward_goal), st.just(dynav.Reward()), st.just(dynav.Reward(progress=1.0)),
    st.sampled_from([np.int64(1), np.float32(0.5), np.uint8(255), np.bool_(True)]))
ARRAYS = st.builds(
    lambda shape, dtype, fill: np.full(shape, fill).astype(dtype),
    st.lists(st.integers(0, 4), max_size=3).map(tuple),
    st.sampled_from([np.int64, np.int8, np.uint64, np.float64, np.float32, np.bool_, object]),
    st.one_of(st.integers(-3, 3), st.sampled_from([0.5, math.nan, 2**40])))
# One level of containers: deep nesting finds nothing new here and makes
# hypothesis's own drawing the bulk of the test's time.
FLAT = st.one_of(SCALARS, ARRAYS)
VALUES = st.one_of(FLAT, st.lists(FLAT, max_size=3), st.tuples(FLAT, FLAT),
                   st.dictionaries(st.sampled_from(["run", "runs", "robot", "name", "x"]), FLAT, max_size=2))


def sim():
    return dynav.Simulation(WORLD, run=0)


def env():
    ENV.reset(seed=0)
    return ENV


def venv():
    VENV.reset(seed=0)
    return VENV


def core():
    return dynav._core.VectorSim(WORLD, 2)


# Every entry point: (a name, the callable made fresh per example).
TARGETS = [
    ("load_world", lambda: dynav.load_world), ("World.from_yaml", lambda: dynav.World.from_yaml),
    ("World.from_dict", lambda: dynav.World.from_dict), ("Simulation", lambda: dynav.Simulation),
    ("run", lambda: dynav.run), ("Env", lambda: dynav.Env), ("VectorEnv", lambda: dynav.VectorEnv),
    ("Reward", lambda: dynav.Reward), ("VectorSim", lambda: dynav._core.VectorSim),
    ("Simulation.step", lambda: sim().step), ("Simulation.__deepcopy__", lambda: sim().__deepcopy__),
    ("Simulation.__setstate__", lambda: sim().__setstate__), ("World.__setstate__", lambda: WORLD.__setstate__),
    ("Env.reset", lambda: env().reset), ("Env.step", lambda: env().step), ("Env.render", lambda: env().render),
    ("Env.close", lambda: env().close), ("VectorEnv.reset", lambda: venv().reset),
    ("VectorEnv.step", lambda: venv().step), ("VectorSim.reset", lambda: core().reset),
    ("VectorSim.step", lambda: core().step), ("VectorSim.step_one", lambda: core().step_one),
    ("VectorSim.record", lambda: core().record), ("VectorSim.ended", lambda: core().ended),
    ("observation_space.contains", lambda: ENV.observation_space.contains),
    ("action_space.contains", lambda: ENV.action_space.contains), ("action_space.seed", lambda: ENV.action_space.seed),
    ("VectorEnv.action_space.contains", lambda: VENV.action_space.contains),
]
KEYWORDS = ["seed", "options", "run", "runs", "jobs", "planner", "threads", "num_envs", "render_mode", "reward",
            "single", "path", "text", "source", "velocity", "action", "actions", "env", "memo"]


@pytest.mark.filterwarnings("ignore:invalid value encountered in cast:RuntimeWarning")
@settings(max_examples=EXAMPLES, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(target=st.sampled_from(TARGETS), world_first=st.booleans(), args=st.lists(VALUES, max_size=3),
       kwargs=st.dictionaries(st.sampled_from(KEYWORDS), VALUES, max_size=2))
def test_any_arguments_give_a_result_or_a_type_or_value_error(target, world_first, args, kwargs):
    name, make = target
    if world_first:
        args = [WORLD] + args
    try:
        make()(*args, **kwargs)
    except EXPECTED:
        pass
    except Exception as error:  # anything else is a bug in the checks
        raise AssertionError("%s(*%r, **%r) raised %r" % (name, args, kwargs, error)) from error


def test_pickled_objects_survive_the_round_trip():
    for thing in (WORLD, sim()):
        assert isinstance(pickle.loads(pickle.dumps(thing)), type(thing))
        assert isinstance(copy.deepcopy(thing), type(thing))
