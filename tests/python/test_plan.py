"""Simulation.plan(): a built-in planner's command and its overlays and
counters from Python, without the planner's name in any of the code that
hands them out (docs/EMBEDDING.md, "Overlays and counters")."""
import os

import pytest

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")


def play_by_plan(world, planner, run):
    """Steps run `run` with the planner's own commands; returns the
    Simulation, the labels of every tick's overlays and the counters' sums."""
    sim = dynav.Simulation(world, run=run, planner=planner)
    labels, sums = set(), {}
    while not sim.done:
        plan = sim.plan()
        labels.add(tuple(o["label"] for o in plan["overlays"]))
        for name, by in plan["counters"].items():
            sums[name] = sums.get(name, 0) + by
        sim.step(plan["command"])
    return sim, labels, sums


@pytest.mark.parametrize("run", [0, 3, 7])
def test_stepping_by_plan_is_the_planners_run(run):
    world = dynav.load_world(TABLE1)
    expected = dynav.run(world, "B", runs=run + 1, jobs=1)[run]
    sim, labels, sums = play_by_plan(world, "B", run)
    got = sim.record
    for key in ("outcome", "iterations", "moves", "ticks", "distance", "min_clearance", "crash_time", "hit"):
        assert got[key] == expected[key], key
    # B's counter, summed from its plans, is its runs.csv column.
    assert sums.get("repulsion_ticks", 0) == expected["repulsion_ticks"]
    # Both of B's overlays on every tick, the empty ones included.
    assert labels == {("repulsion", "on course")}


def test_overlays_have_the_shapes_of_their_kind():
    world = dynav.load_world(TABLE1)
    sim = dynav.Simulation(world, run=0, planner="B")
    seen_disks = False
    while not sim.done and not seen_disks:
        plan = sim.plan()
        shaded, course = plan["overlays"]
        assert shaded["kind"] == "cells" and course["kind"] == "disks"
        assert all(isinstance(c, tuple) and len(c) == 2 for c in shaded["cells"])
        for x, y, radius in course["disks"]:
            seen_disks = True
            assert radius > 0
            # A ringed obstacle is one the robot senses this tick.
            assert any(abs(row[0] - x) < 1e-9 and abs(row[1] - y) < 1e-9 and row[4] == radius
                       for row in sim.obstacles)
        sim.step(plan["command"])
    assert seen_disks, "B met no obstacle on a collision course in run 0"
    a = dynav.Simulation(world, run=0, planner="A").plan()
    assert a["overlays"] == [] and a["counters"] == {}
    assert len(a["path"]) >= 2 and a["path"][0] == dynav.Simulation(world, run=0).robot_cell


def test_plan_after_the_end_is_a_value_error():
    world = dynav.load_world(TABLE1)
    sim, _, _ = play_by_plan(world, "A", 1)
    with pytest.raises(ValueError, match="has ended"):
        sim.plan()
