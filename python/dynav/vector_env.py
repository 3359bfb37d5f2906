"""dynav.VectorEnv: num_envs dynav runs stepped together in C++ (one call a
step, the GIL released, a worker pool for large num_envs), with the
Gymnasium vector API: batched arrays and next-step autoreset."""
import numpy as np

from . import _core
from .env import OUTCOMES, ResetNeeded
from .observation import batch_spaces, single_spaces
from .reward import Reward
from .seeding import np_random as _np_random

try:
    import gymnasium as _gym
    _Base = _gym.vector.VectorEnv if int(_gym.__version__.split(".")[0]) >= 1 else object
except (ImportError, AttributeError, ValueError):
    _Base = object


class VectorEnv(_Base):
    """num_envs runs of one world (docs/EMBEDDING.md, "VectorEnv").

    Observations are dynav.Env's stacked: robot (N, 2), goal (N, 2),
    obstacles (N, K, 6), grid (N, h, w) (and pose (N, 3), command (N, 2) for a
    continuous robot); actions are dynav.Env's stacked, (N, 2); step returns reward float64 (N,),
    terminated and truncated bool (N,) and info {"run": int64 (N,), "_run":
    all True} plus, for the envs whose episode ended on this step, "record"
    (an object array, None elsewhere) and its mask "_record".

    Autoreset is Gymnasium's next-step mode: the step after an env's episode
    ends ignores that env's action and starts its next run, returning the
    new run's first observation with reward 0 and neither flag set. Runs are
    handed out in env order: reset(seed=S) plays S, S+1, ..., S+N-1, and
    the autoresets go on with S+N, S+N+1, ...; reset() without a seed goes
    on from the last run handed out (0, ..., N-1 at first); seed may also
    be a list of N runs, and options={"runs": [...]} names them without
    seeding np_random.
    """

    metadata = {"autoreset_mode": "NextStep", "render_modes": []}
    render_mode = None
    spec = None
    closed = False

    def __init__(self, world, num_envs, planner="", threads=None, reward=None):
        reward = Reward() if reward is None else reward
        if not isinstance(reward, Reward):
            raise TypeError("reward must be a dynav.Reward, got %r" % (reward,))
        self._core = _core.VectorSim(world, num_envs, planner, threads=threads, **reward.as_kwargs())
        self.world = world
        self.reward = reward
        self.num_envs = self._core.num_envs
        self.single_observation_space, self.single_action_space = single_spaces(self._core)
        self.observation_space, self.action_space = batch_spaces(
            self.single_observation_space, self.single_action_space, self.num_envs)
        self._np_random = None
        self._np_random_seed = None
        self._started = False
        self._all = np.ones(self.num_envs, dtype=bool)

    @property
    def threads(self):
        """Threads that step the envs, the caller's included."""
        return self._core.threads

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random, self._np_random_seed = _np_random()
        return self._np_random

    @property
    def unwrapped(self):
        return self

    def _runs(self, seed, options):
        n = self.num_envs
        if options is not None:
            if not isinstance(options, dict) or not set(options) <= {"runs"}:
                raise ValueError("options must be None or {'runs': [N run indices]}, got %r" % (options,))
            if "runs" in options:
                return options["runs"]
        if seed is None:
            start = self._core.next_run
            return list(range(start, start + n))
        if isinstance(seed, (list, tuple, np.ndarray)):
            return list(seed)
        self._np_random, self._np_random_seed = _np_random(seed)
        return list(range(int(seed), int(seed) + n))

    def reset(self, *, seed=None, options=None):
        runs = self._runs(seed, options)
        if isinstance(seed, (list, tuple, np.ndarray)) and len(seed) > 0:
            self._np_random, self._np_random_seed = _np_random(seed[0])
        obs, run = self._core.reset(runs)
        self._started = True
        return obs, {"run": run, "_run": self._all.copy()}

    def step(self, actions):
        if not self._started:
            raise ResetNeeded("call reset() before step()")
        obs, reward, terminated, truncated, run, status = self._core.step(actions)
        info = {"run": run, "_run": self._all.copy()}
        ended = status != 0
        if ended.any():
            records = np.full(self.num_envs, None, dtype=object)
            outcomes = np.full(self.num_envs, None, dtype=object)
            for i in np.flatnonzero(ended):
                records[i] = self._core.record(int(i))
                outcomes[i] = OUTCOMES[status[i]]
            info.update(record=records, _record=ended, outcome=outcomes, _outcome=ended.copy())
        return obs, reward, terminated, truncated, info

    def render(self):
        return None

    def close(self, **kwargs):
        self.closed = True

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False

    def __del__(self):
        pass
