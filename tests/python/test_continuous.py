"""A continuous robot from Python (docs/MODEL.md, "Continuous robots"):
Simulation.step takes the model's command, a holonomic robot's velocity
(vx, vy) or a unicycle's twist (speed, omega), Simulation.plan hands it
out in the same form, and a run stepped by plan is dynav.run's run."""
import copy
import math
import os
import pickle

import pytest

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
KINEMATICS = os.path.join(ROOT, "worlds", "kinematics")
KEYS = ("outcome", "iterations", "moves", "ticks", "distance", "min_clearance", "crash_time", "mean_abs_jerk",
        "angular_effort")


def world(model):
    return dynav.load_world(os.path.join(KINEMATICS, "table1-%s.yaml" % model))


@pytest.mark.parametrize("model,planner,run", [("unicycle", "A", 0), ("unicycle", "dwa", 2), ("holonomic", "B", 1)])
def test_stepping_by_plan_is_the_planners_run(model, planner, run):
    w = world(model)
    expected = dynav.run(w, planner, runs=run + 1, jobs=1)[run]
    sim = dynav.Simulation(w, run=run, planner=planner)
    while not sim.done:
        command = sim.plan()["command"]
        assert len(command) == 2 and all(isinstance(c, float) for c in command)
        sim.step(command)
    for key in KEYS:
        assert sim.record[key] == expected[key], key


def test_a_command_outside_the_limits_raises_and_plays_nothing():
    sim = dynav.Simulation(world("unicycle"), planner="A")
    for command, limit in [((1.5, 0.0), "max_speed"), ((0.2, 0.0), None), ((0.4, 0.0), None),
                           ((0.4, 2.0), "max_omega"), ((0.4, 0.9), "max_alpha"), ((1.0, 0.0), "max_accel")]:
        if limit is None:
            sim.step(command)
            continue
        tick = sim.tick
        with pytest.raises(ValueError, match=limit):
            sim.step(command)
        assert sim.tick == tick  # nothing played
    holonomic = dynav.Simulation(world("holonomic"), planner="A")
    with pytest.raises(ValueError, match="max_speed"):
        holonomic.step((0.8, 0.8))  # norm 1.13 above max_speed 1
    for bad in [(0.5,), "11", None, (0.5, math.nan), (0.5, "x")]:
        with pytest.raises((TypeError, ValueError)):
            holonomic.step(bad)


@pytest.mark.parametrize("model", ["unicycle", "holonomic"])
def test_pickle_and_copy_replay_the_continuous_commands(model):
    sim = dynav.Simulation(world(model), planner="A")
    for _ in range(12):
        sim.step(sim.plan()["command"])
    for twin in (pickle.loads(pickle.dumps(sim)), copy.copy(sim), copy.deepcopy(sim)):
        assert twin.tick == sim.tick
        assert twin.pose == sim.pose and twin.velocity == sim.velocity
        twin.step(twin.plan()["command"])
        assert twin.tick == sim.tick + 1
