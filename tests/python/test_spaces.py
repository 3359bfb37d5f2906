"""dynav.spaces: gymnasium's Box, Discrete, MultiDiscrete and Dict semantics
(the classes of their own when gymnasium is missing)."""
import numpy as np
import pytest

from dynav import spaces


def test_box_samples_inside_and_contains_by_shape_dtype_and_bounds():
    box = spaces.Box(0, np.array([3, 5]), shape=(2,), dtype=np.int64)
    box.seed(4)
    samples = [box.sample() for _ in range(300)]
    assert all(box.contains(s) and s.dtype == np.int64 for s in samples)
    assert {int(s[0]) for s in samples} == {0, 1, 2, 3}  # inclusive bounds
    assert not box.contains(np.array([4, 0])) and not box.contains(np.array([0, 0, 0]))
    assert not box.contains(np.array([0.5, 0.0]))  # float64 cannot cast to int64 safely
    unbounded = spaces.Box(-np.inf, np.inf, shape=(3, 2), dtype=np.float64)
    assert unbounded.sample().shape == (3, 2) and unbounded.contains(unbounded.sample())
    assert box.shape == (2,) and box.dtype == np.int64 and list(box.high) == [3, 5]


def test_seeding_makes_samples_repeat():
    a, b = spaces.MultiDiscrete([3, 3], start=[-1, -1]), spaces.MultiDiscrete([3, 3], start=[-1, -1])
    a.seed(9)
    b.seed(9)
    assert all(np.array_equal(a.sample(), b.sample()) for _ in range(20))
    seen = {tuple(a.sample()) for _ in range(500)}
    assert seen == {(x, y) for x in (-1, 0, 1) for y in (-1, 0, 1)}
    assert a.contains(np.array([-1, 1])) and not a.contains(np.array([2, 0])) and not a.contains("ab")


def test_discrete():
    d = spaces.Discrete(4, start=2)
    d.seed(0)
    assert {int(d.sample()) for _ in range(200)} == {2, 3, 4, 5}
    assert d.contains(5) and not d.contains(6) and not d.contains(2.0)


def test_dict_seeds_each_key_and_contains_only_its_keys():
    space = spaces.Dict({"a": spaces.Discrete(3), "b": spaces.Box(0, 1, shape=(2,), dtype=np.float64)})
    space.seed(1)
    first = space.sample()
    space.seed(1)
    again = space.sample()
    assert first["a"] == again["a"] and np.array_equal(first["b"], again["b"])
    assert space.contains(first)
    assert not space.contains({"a": 0}) and not space.contains([0, 1])
    assert set(space.keys()) == {"a", "b"} and isinstance(space["b"], spaces.Box)


@pytest.mark.skipif(spaces.GYMNASIUM, reason="gymnasium's own classes are used")
def test_bad_definitions_are_refused():
    with pytest.raises(ValueError):
        spaces.Box(2, 1, shape=(1,))
    with pytest.raises(ValueError):
        spaces.Discrete(0)
