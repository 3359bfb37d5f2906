"""Env.render() with render_mode="rgb_array": the OSMesa frame of the
current state, and rendering changes nothing of the run."""
import os

import numpy as np
import pytest

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")
ROBOT = (0, 60, 170)      # kRobotColour of include/dynav/render.h
OBSTACLE = (214, 39, 40)  # kObstacleColour

pytestmark = pytest.mark.skipif(not hasattr(dynav._core, "Renderer"), reason="built without the renderer")


def has_colour(image, rgb):
    return bool(np.all(image == np.array(rgb, dtype=np.uint8), axis=2).any())


def test_render_draws_the_current_state_as_rgb():
    env = dynav.Env(dynav.load_world(TABLE1), render_mode="rgb_array")
    env.reset(seed=2)
    first = env.render()
    assert first.shape == (400, 400, 3) and first.dtype == np.uint8
    assert has_colour(first, ROBOT) and has_colour(first, OBSTACLE)
    for _ in range(20):
        env.step((1, 1))
    later = env.render()
    assert not np.array_equal(first, later)  # the robot and the obstacles moved
    assert np.array_equal(env.render(), later)  # the same state draws the same
    assert dynav.Env(dynav.load_world(TABLE1)).render() is None  # no render_mode


def test_rendering_changes_nothing_of_the_run():
    world = dynav.load_world(TABLE1)
    drawn, plain = dynav.Env(world, render_mode="rgb_array"), dynav.Env(world)
    moves = np.random.default_rng(3).integers(-1, 2, size=(300, 2))
    for env in (drawn, plain):
        env.reset(seed=5)
    for move in moves:
        a, b = drawn.step(move), plain.step(move)
        assert all(np.array_equal(a[0][k], b[0][k]) for k in a[0]) and a[1:] == b[1:]
        if a[2] or a[3]:
            drawn.reset()
            plain.reset()
    with pytest.raises(ValueError, match="render_mode"):
        dynav.Env(world, render_mode="human")
