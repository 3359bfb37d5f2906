"""Worlds from a path, YAML text and a dict; what World exposes; pickling
and copying World and Simulation."""
import copy
import os
import pathlib
import pickle

import numpy as np
import pytest

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")

LISTED = """
name: listed
runs: 3
max_ticks: 300
arena: {width: 30, height: 20}
robot: {start: [1, 1], goal: [28, 18], max_speed: 2}
obstacles:
  list:
    - {position: [10.5, 10.5], velocity: [0.5, 0.0], radius: 1.0}
    - {position: [20.5, 5.5], velocity: [0.0, -0.25], radius: 2.0}
planners:
  A: {type: astar, sensing_radius: 12}
"""


def test_a_path_may_be_a_str_or_path_like():
    by_str = dynav.load_world(TABLE1)
    by_path = dynav.load_world(pathlib.Path(TABLE1))
    assert by_str.to_yaml() == by_path.to_yaml()


def test_a_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError) as caught:
        dynav.load_world(tmp_path / "absent.yaml")
    assert caught.value.filename == str(tmp_path / "absent.yaml")
    with pytest.raises(TypeError, match="path must be a str or os.PathLike"):
        dynav.load_world(3)


def test_yaml_text_and_a_dict_give_the_world_the_file_gives():
    from_file = dynav.load_world(TABLE1)
    with open(TABLE1) as f:
        from_text = dynav.World.from_yaml(f.read())
    assert from_text.to_yaml().replace("<string>", "") == from_file.to_yaml().replace(TABLE1, "")
    as_dict = {"name": "d", "arena": {"width": 30, "height": 20}, "robot": {"goal": [28, 18]},
               "obstacles": {"count": 2}, "planners": {"A": {"type": "astar"}}}
    w = dynav.World.from_dict(as_dict)
    assert (w.name, w.arena["width"], w.robot["goal"], w.obstacles["count"]) == ("d", 30, (28, 18), 2)
    # Their runs play as the file's do.
    assert dynav.run(from_text, "A", runs=3) == dynav.run(from_file, "A", runs=3)


def test_bad_text_and_dicts_raise_the_loaders_message():
    with pytest.raises(dynav.InputError, match=r"<string>:1:.*robot"):
        dynav.World.from_yaml("robot: 3\n")
    with pytest.raises(dynav.InputError, match="max_speed"):
        dynav.World.from_dict({"robot": {"max_speed": 0}})
    with pytest.raises(TypeError):
        dynav.World.from_dict({"robot": object()})
    with pytest.raises(TypeError):
        dynav.World.from_dict([1, 2])


def test_world_exposes_its_parts():
    w = dynav.World.from_yaml(LISTED)
    assert (w.name, w.runs, w.max_ticks, w.planners) == ("listed", 3, 300, ["A"])
    assert w.arena == {"width": 30, "height": 20, "map_path": None, "blocked": None}
    assert w.robot["start"] == (1, 1) and w.robot["goal"] == (28, 18) and w.robot["max_speed"] == 2
    assert w.robot["goal_tolerance"] == 2.0  # v_max when not given
    assert w.sensing == {"A": {"sensing_radius": 12.0, "safety_margin": 0.5}}
    rows = w.obstacles["list"]
    assert rows.shape == (2, 6) and list(rows[:, 5]) == [0, 1]  # the ids
    assert list(rows[1, :5]) == [20.5, 5.5, 0.0, -0.25, 2.0]
    # A Simulation's obstacle rows carry the same ids.
    sim = dynav.Simulation(w, run=0)
    assert set(sim.obstacles[:, 5]) <= {0.0, 1.0}
    assert "listed" in repr(w)


def test_world_pickles_and_copies_to_a_world_that_runs_alike():
    w = dynav.load_world(TABLE1)
    for other in (pickle.loads(pickle.dumps(w)), copy.copy(w), copy.deepcopy(w)):
        assert other.to_yaml() == w.to_yaml()
        assert dynav.run(other, "A", runs=2) == dynav.run(w, "A", runs=2)


def test_a_simulation_pickles_and_copies_mid_run():
    w = dynav.load_world(TABLE1)
    sim = dynav.Simulation(w, run=4)
    for _ in range(30):
        sim.step((1, 1))
    for other in (pickle.loads(pickle.dumps(sim)), copy.copy(sim), copy.deepcopy(sim)):
        assert (other.tick, other.robot_cell, other.run) == (sim.tick, sim.robot_cell, 4)
        assert np.array_equal(other.obstacles, sim.obstacles) and np.array_equal(other.grid, sim.grid)
        # And both go on alike.
        a, b = other, copy.copy(sim)
        while not a.done:
            assert a.step((1, 1)) == b.step((1, 1))
        assert b.done and a.record == b.record
