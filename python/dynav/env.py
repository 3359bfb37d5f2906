"""dynav.Env: one dynav run per episode, with the Gymnasium Env API. It
subclasses gymnasium.Env when gymnasium is importable and needs it not."""
from . import _core
from .observation import single_spaces
from .reward import Reward
from .seeding import np_random as _np_random

try:
    import gymnasium as _gym
    _Base = _gym.Env
except ImportError:
    _gym = None

    class _Base:
        """What gymnasium.Env gives its subclasses, for when it is missing."""
        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        _np_random = None
        _np_random_seed = None

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random, self._np_random_seed = _np_random()
            return self._np_random

        @np_random.setter
        def np_random(self, value):
            self._np_random, self._np_random_seed = value, -1

        @property
        def np_random_seed(self):
            if self._np_random is None:
                self._np_random, self._np_random_seed = _np_random()
            return self._np_random_seed

        @property
        def unwrapped(self):
            return self

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random, self._np_random_seed = _np_random(seed)

        def render(self):
            return None

        def close(self):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *args):
            self.close()
            return False


# Indexed by the core's status codes; "invalid" (a command outside the
# robot's limits) never comes from step(), which raises ValueError first.
OUTCOMES = ("running", "reached", "crashed", "timeout", "invalid")


class ResetNeeded(ValueError):
    """step() before reset(), or after the episode ended."""


class Env(_Base):
    """One robot run per episode of a dynav world (docs/EMBEDDING.md).

    observation: a dict
      robot     int64 (2,)        the robot's cell (x, y)
      goal      int64 (2,)        the goal cell (x, y)
      obstacles float64 (K, 6)    x, y, vx, vy, radius, id of the obstacles sensed
                                  this tick; K is the world's obstacle count and
                                  rows past the sensed ones have id -1 (zeros else)
      grid      uint8 (h, w)      [y, x], 1 where the planners see a blocked cell
      scan      float64 (B,)      only when robot.sensor is a lidar: its B beams'
                                  ranges as the planner gets them (latency applied;
                                  the range where nothing returned or before the
                                  first reading arrives); the obstacles are then its
                                  estimates, ids its tracks' (unbounded)
      pose      float64 (3,)      continuous robots only: x, y of its centre and a
                                  unicycle's heading (radians, 0 for holonomic)
      command   float64 (2,)      continuous robots only: the last command played,
                                  the model's pair below ((0, 0) at the start)
    action: the robot model's command (World.robot["model"]):
      grid       (vx, vy), integers in [-max_speed, max_speed] (MultiDiscrete
                 with start);
      holonomic  a velocity (vx, vy), a Box of [-max_speed, max_speed] each;
      unicycle   a twist (speed, omega), a Box of [-max_speed, max_speed] x
                 [-max_omega, max_omega].
      A continuous action is what the robot is asked for: the env plays the
      reachable command nearest it (the last command moved towards it by at
      most max_accel, and max_alpha, then capped at max_speed; the observed
      `command` says what was played), so every action of the space is valid.
    reward: dynav.Reward (default +1 reaching the goal, -1 crashing, -0.001 a tick).
    render(): with render_mode="rgb_array", the frame `dynav render` would draw
    of the current state, an (H, W, 3) uint8 array; None without a render_mode.
    terminated: reached or crashed; truncated: the world's max_ticks ran out.
    info: {"run": the run index, "outcome": "running" or the end, and, once
    the episode ends, "record": the runs.csv columns}.

    reset(seed=K) seeds np_random with K and plays run K of the world (the same
    obstacles as run K of `dynav run`); without a seed, runs follow on from the
    last (0, 1, 2, ... at first); options={"run": K} plays run K and leaves
    np_random alone.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    RENDER_SIZE = 400  # pixels, square

    def __init__(self, world, planner="", render_mode=None, reward=None):
        reward = Reward() if reward is None else reward
        if not isinstance(reward, Reward):
            raise TypeError("reward must be a dynav.Reward, got %r" % (reward,))
        # `is None` and a str test first: `in` would compare an array elementwise.
        if render_mode is not None and not (isinstance(render_mode, str) and render_mode == "rgb_array"):
            raise ValueError("render_mode must be None or 'rgb_array', got %r" % (render_mode,))
        self._core = _core.VectorSim(world, 1, planner, threads=1, frames=render_mode is not None,
                                     **reward.as_kwargs())
        self._renderer = None
        self.world = world
        self.planner = planner
        self.reward = reward
        self.render_mode = render_mode
        self.observation_space, self.action_space = single_spaces(self._core)
        self._next_run = 0
        self._run = None
        self._ended = True
        self._started = False

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)  # seeds np_random as gymnasium does
        run = self._next_run if seed is None else seed
        if options is not None:
            if not isinstance(options, dict) or not set(options) <= {"run"}:
                raise ValueError("options must be None or {'run': K}, got %r" % (options,))
            run = options.get("run", run)
        obs, runs = self._core.reset([run], single=True)
        self._run = int(runs[0])
        self._next_run = self._run + 1
        self._ended = False
        self._started = True
        return obs, {"run": self._run, "outcome": "running"}

    def step(self, action):
        if self._ended:
            raise ResetNeeded("call reset() before step()" if not self._started else
                              "the episode has ended: call reset()")
        obs, reward, terminated, truncated, _, status = self._core.step_one(action)
        outcome = OUTCOMES[status[0]]
        info = {"run": self._run, "outcome": outcome}
        if outcome != "running":
            self._ended = True
            info["record"] = self._core.record(0)
        return obs, float(reward[0]), bool(terminated[0]), bool(truncated[0]), info

    def render(self):
        """With render_mode="rgb_array", the current state drawn as `dynav render`
        draws a frame (OSMesa, 400 x 400): an (H, W, 3) uint8 array."""
        if self.render_mode is None:
            return None
        if not hasattr(_core, "Renderer"):
            raise RuntimeError("dynav was built without its renderer (DYNAV_BUILD_RENDER=OFF)")
        if self._renderer is None:
            self._renderer = _core.Renderer(self.RENDER_SIZE)
        return self._renderer.render(self._core, 0)

    def close(self):
        pass
