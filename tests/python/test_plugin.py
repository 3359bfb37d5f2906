"""A planner plugin from Python: dynav.load_plugin registers the example's
greedy type, which worlds then name and dynav.run plays; bad plugins raise
one error naming the file."""
import os

import pytest

import dynav

PLUGINS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(dynav._core.__file__))), "..", "plugins")
GREEDY = os.path.join(PLUGINS, "greedy.so")

WORLD = """
arena: {width: 12, height: 12}
robot: {start: [1, 1], goal: [9, 5]}
obstacles: {count: 0}
runs: 2
planners:
  G: {type: greedy, patience: 3}
"""


def test_the_example_plugin_runs_from_python():
    assert dynav.load_plugin(GREEDY) == ["greedy"]
    assert dynav.load_plugin(GREEDY) == ["greedy"]  # once per path
    world = dynav.World.from_yaml(WORLD)
    records = dynav.run(world, "G", runs=2)
    assert [r["outcome"] for r in records] == ["reached", "reached"]
    # 3 waits, then 4 diagonal and 4 straight moves.
    assert records[0]["moves"] == 11
    assert records[0]["distance"] == pytest.approx(4 * 2 ** 0.5 + 4)
    with pytest.raises(dynav.InputError, match="planners.G.patience: must be in"):
        dynav.World.from_yaml(WORLD.replace("patience: 3", "patience: -1"))


def test_bad_plugins_raise_one_error_naming_the_file():
    with pytest.raises(FileNotFoundError):
        dynav.load_plugin(os.path.join(PLUGINS, "missing.so"))
    with pytest.raises(dynav.InputError, match="empty_plugin.so: error: registers no planner type"):
        dynav.load_plugin(os.path.join(PLUGINS, "empty_plugin.so"))
    with pytest.raises(dynav.InputError, match="is no dynav plugin"):
        dynav.load_plugin(os.path.join(PLUGINS, "not_a_plugin.so"))
    with pytest.raises(TypeError):
        dynav.load_plugin(3)
