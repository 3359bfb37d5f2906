"""dynav: a robot among moving obstacles (docs/EMBEDDING.md).

load_world / World, Simulation and run drive runs as the command line does;
Env and VectorEnv are the Gymnasium API over them; spaces holds the spaces
(gymnasium's when importable)."""
from ._core import InputError, Interrupted, Simulation, World, load_world, run
from . import spaces
from .env import Env, ResetNeeded
from .reward import Reward
from .vector_env import VectorEnv

__all__ = ["Env", "InputError", "Interrupted", "ResetNeeded", "Reward", "Simulation", "VectorEnv", "World",
           "load_world", "run", "spaces"]
