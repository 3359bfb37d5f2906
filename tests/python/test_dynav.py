"""The Python module's contract (docs/EMBEDDING.md), against the dynav command."""
import csv
import glob
import os
import subprocess

import numpy as np
import pytest

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DYNAV = os.path.join(ROOT, "build", "dynav")
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")


def csv_text(value):
    """A value as runs.csv writes it."""
    if value is None:
        return ""
    if isinstance(value, float):
        return "%.10g" % value
    return str(value)


def cli_rows(tmp_path, world, runs, planner):
    out = tmp_path / "out"
    subprocess.run([DYNAV, "run", world, "--runs", str(runs), "--planners", planner, "--quiet",
                    "--out", str(out)], check=True, capture_output=True)
    name = os.path.splitext(os.path.basename(world))[0]
    with open(out / name / "runs.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_run_by_name_equals_the_command_line(tmp_path):
    world = dynav.load_world(TABLE1)
    rows = dynav.run(world, "A", runs=20, jobs=2)
    expected = cli_rows(tmp_path, TABLE1, 20, "A")
    assert len(rows) == len(expected) == 20
    for got, want in zip(rows, expected):
        # The runs.csv columns, and the message of an invalid run (none here).
        assert set(got) == set(want) | {"message"}
        assert got["message"] == ""
        for key in want:
            assert csv_text(got[key]) == want[key], (key, got, want)


def greedy(sim):
    """Steps toward the goal unless a sensed cell blocks the way; waits otherwise."""
    x, y = sim.robot_cell
    gx, gy = sim.goal
    vx = (gx > x) - (gx < x)
    vy = (gy > y) - (gy < y)
    if sim.grid[y + vy, x + vx]:
        return (0, 0)
    return (vx, vy)


class ObservedSim:
    """What greedy reads of a Simulation, from an Env observation."""

    def __init__(self, obs):
        self.robot_cell = tuple(int(v) for v in obs["robot"])
        self.goal = tuple(int(v) for v in obs["goal"])
        self.grid = obs["grid"]


def test_a_python_planner_through_run_equals_stepping_by_hand():
    world = dynav.load_world(TABLE1)
    through_run = dynav.run(world, greedy, runs=4)
    by_hand = []
    for run in range(4):
        sim = dynav.Simulation(world, run=run)
        status = "running"
        while status == "running":
            assert sim.record is None
            status = sim.step(greedy(sim))
        assert status == sim.record["outcome"]
        assert status in ("reached", "crashed", "timeout")
        by_hand.append(sim.record)
    # run names the records after the callable; by hand they are the world's first planner's.
    assert [r.pop("planner") for r in through_run] == ["greedy"] * 4
    assert [r.pop("planner") for r in by_hand] == ["A"] * 4
    assert through_run == by_hand
    assert [r["run"] for r in by_hand] == [0, 1, 2, 3]


TABLE1_WORLDS = sorted(glob.glob(os.path.join(ROOT, "worlds", "**", "table1*.yaml"), recursive=True))
# What each robot model says of the move (3, 3) at max_speed 1; the grid's otherwise.
OVER_LIMIT = {"table1-holonomic.yaml": "commanded speed 4.242640687119285 above max_speed 1",
              "table1-unicycle.yaml": "commanded an integer move, not a (speed, omega) twist, for a unicycle"}


@pytest.mark.parametrize("path", TABLE1_WORLDS, ids=os.path.basename)
def test_an_over_limit_move_through_run_ends_every_run_invalid(path):
    world = dynav.load_world(path)
    assert world.robot["max_speed"] == 1
    rows = dynav.run(world, lambda s: (3, 3), runs=3)
    assert len(rows) == 3
    for run, row in enumerate(rows):
        # Nothing moved: the invalid tick counts in ticks and iterations only.
        assert (row["outcome"], row["crashed"], row["moves"], row["distance"], row["ticks"],
                row["iterations"], row["hit"], row["spl"], row["ticks_to_goal"]) == \
            ("invalid", 0, 0, 0.0, 1, 1, None, 0.0, -1), row
        # A continuous robot's records have its motion metrics; nothing moved, so both are 0.
        continuous = os.path.basename(path) in OVER_LIMIT
        assert ("mean_abs_jerk" in row, "angular_effort" in row) == (continuous, continuous), row
        if continuous:
            assert (row["mean_abs_jerk"], row["angular_effort"]) == (0.0, 0.0)
        what = OVER_LIMIT.get(os.path.basename(path), "commanded (3, 3), outside the robot's max_speed 1")
        assert row["message"] == "planner '<lambda>' at run %d, tick 0 %s; the run ends invalid" % (run, what)


def test_an_over_limit_move_after_honest_ones_keeps_their_moves():
    world = dynav.load_world(TABLE1)

    def late_cheat(sim):
        return (1, 1) if sim.tick < 5 else (-2, 0)

    row = dynav.run(world, late_cheat, runs=1)[0]
    assert (row["outcome"], row["moves"], row["ticks"], row["iterations"]) == ("invalid", 5, 6, 6)
    assert row["distance"] == pytest.approx(5 * 2 ** 0.5)
    assert "planner 'late_cheat' at run 0, tick 5 commanded (-2, 0)" in row["message"]
    # Simulation.step keeps refusing the move itself, and plays nothing.
    sim = dynav.Simulation(world, run=0)
    with pytest.raises(ValueError, match="max_speed"):
        sim.step((3, 3))
    assert sim.tick == 0 and sim.record is None
    assert dynav.env.OUTCOMES[4] == "invalid"


def test_the_initial_state_is_the_worlds():
    world = dynav.load_world(TABLE1)
    sim = dynav.Simulation(world, run=0)
    assert sim.tick == 0
    assert sim.robot_cell == (1, 1)
    assert sim.goal == (98, 98)
    assert sim.max_speed == 1
    obstacles = sim.obstacles
    assert obstacles.dtype == np.float64 and obstacles.shape[1] == 6
    grid = sim.grid
    assert grid.dtype == np.uint8 and grid.shape == (100, 100)
    for x, y, _, _, radius, _ in obstacles:
        assert radius > 0
        assert grid[int(y), int(x)] != 0  # indexed [y, x]
    # The last column is the obstacle's id: distinct indices of the world's obstacles.
    ids = obstacles[:, 5]
    assert len(set(ids)) == len(ids) and all(0 <= i < 5 and i == int(i) for i in ids)
    assert sim.step((1, 1)) == "running"
    assert sim.tick == 1 and sim.robot_cell == (2, 2)
    with pytest.raises(ValueError):
        sim.step((2, 0))  # faster than max_speed


def test_the_arrays_of_a_tick_are_read_only_and_keep_their_tick():
    world = dynav.load_world(TABLE1)
    sim = dynav.Simulation(world, run=0)
    grid, obstacles = sim.grid, sim.obstacles
    assert sim.grid is grid and sim.obstacles is obstacles  # built once a tick
    for array in (grid, obstacles):
        with pytest.raises(ValueError):
            array[0, 0] = 7
    before_grid, before_obstacles = grid.copy(), obstacles.copy()
    while sim.step((1, 1)) == "running" and np.array_equal(sim.obstacles[:, :2], before_obstacles[:, :2]):
        pass
    # The obstacles moved: the new tick has new arrays, the old ones their values.
    assert sim.obstacles is not obstacles and sim.grid is not grid
    assert not np.array_equal(sim.obstacles[:, :2], before_obstacles[:, :2])
    assert np.array_equal(grid, before_grid) and np.array_equal(obstacles, before_obstacles)


def test_a_bad_world_raises_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nrobot:\n  max_speed: 0\n")
    with pytest.raises(dynav.InputError) as caught:
        dynav.load_world(str(bad))
    assert isinstance(caught.value, ValueError)
    cli = subprocess.run([DYNAV, "check", str(bad)], capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(caught.value) in cli.stderr
    assert str(caught.value).startswith(str(bad) + ":3:")


def test_env_plays_the_run_its_seed_names():
    world = dynav.load_world(TABLE1)
    env = dynav.Env(world)
    obs, info = env.reset(seed=3)
    assert info == {"run": 3, "outcome": "running"}
    assert tuple(obs["robot"]) == (1, 1) and tuple(obs["goal"]) == (98, 98)
    assert obs["grid"].shape == (100, 100) and obs["obstacles"].shape == (5, 6)
    total, steps = 0.0, 0
    terminated = truncated = False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(greedy(ObservedSim(obs)))
        total += reward
        steps += 1
    by_hand = dynav.run(world, greedy, runs=4)[3]
    assert by_hand["planner"] == "greedy"  # run records a callable's name
    by_hand["planner"] = "A"  # the Env's runs are sensed and named as the world's first planner
    assert info["record"] == by_hand
    assert reward == {"reached": 1.0, "crashed": -1.0, "timeout": -0.001}[by_hand["outcome"]]
    assert terminated == (by_hand["outcome"] != "timeout") and truncated == (not terminated)
    assert steps == by_hand["ticks"]
    assert env.reset()[1]["run"] == 4  # then the next run
