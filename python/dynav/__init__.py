"""dynav: a robot among moving obstacles (docs/EMBEDDING.md).

load_world / World, Simulation and run drive runs as the command line does;
Env and VectorEnv are the Gymnasium API over them; spaces holds the spaces
(gymnasium's when importable)."""
import os as _os
import sys as _sys

# _core's symbols are made global, so that planner plugins (load_plugin)
# resolve dynav's functions against it, as they do against the dynav program.
_flags = _sys.getdlopenflags()
_sys.setdlopenflags(_flags | _os.RTLD_GLOBAL)
try:
    from ._core import InputError, Interrupted, Simulation, World, load_plugin, load_world, run
finally:
    _sys.setdlopenflags(_flags)
from . import spaces
from .env import Env, ResetNeeded
from .reward import Reward
from .vector_env import VectorEnv

__all__ = ["Env", "InputError", "Interrupted", "ResetNeeded", "Reward", "Simulation", "VectorEnv", "World",
           "load_plugin", "load_world", "run", "spaces"]
