"""Seeding as gymnasium.utils.seeding.np_random (its own when importable): a
PCG64 Generator from a SeedSequence of the seed (fresh entropy for None)."""
import numpy as np


def np_random(seed=None):
    """(generator, seed used); seed must be None or a non-negative int."""
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))):
        raise TypeError("seed must be None or a non-negative integer, got %r (%s)" % (seed, type(seed).__name__))
    if seed is not None and seed < 0:
        raise ValueError("seed must be None or a non-negative integer, got %r" % (seed,))
    sequence = np.random.SeedSequence(None if seed is None else int(seed))
    return np.random.Generator(np.random.PCG64(sequence)), sequence.entropy


try:
    from gymnasium.utils.seeding import np_random  # noqa: F811
except ImportError:
    pass
