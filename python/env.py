# dynav.Env: the Gymnasium API over dynav.Simulation. Run by the module at
# import (python/dynav_module.cc embeds this file); subclasses gymnasium.Env
# when gymnasium is importable and needs it not.
try:
    import gymnasium as _gym
    _Base = _gym.Env
except ImportError:
    _gym = None
    _Base = object
import numpy as _np


class Env(_Base):
    """One robot run per episode of a dynav world.

    observation: a dict
      robot     int64 (2,)        the robot's cell (x, y)
      goal      int64 (2,)        the goal cell (x, y)
      obstacles float64 (N, 5)    x, y, vx, vy, radius of the obstacles sensed this tick
      grid      uint8 (h, w)      [y, x], 1 where the planners see a blocked cell
    action: (vx, vy), integers in [-max_speed, max_speed]: the move of this tick.
    reward: +1 on reaching the goal, -1 on a crash, else -0.001 per tick.
    terminated: reached or crashed; truncated: the world's max_ticks ran out.
    info: {"run": the run index, "outcome": "running" or the end, and, once
    the episode ends, "record": the runs.csv columns}.

    reset(seed=K) plays run K of the world (the same obstacles as run K of
    `dynav run`); without a seed, the runs follow 0, 1, 2, ...; options may
    give {"run": K} too.
    """

    metadata = {"render_modes": []}

    def __init__(self, world, planner=""):
        self.world = world
        self.planner = planner
        self._next_run = 0
        self.sim = None
        if _gym is not None:
            from gymnasium import spaces
            probe = Simulation(world, run=0, planner=planner)
            v = probe.max_speed
            h, w = probe.grid.shape
            self.action_space = spaces.MultiDiscrete([2 * v + 1, 2 * v + 1], start=[-v, -v])
            # "obstacles" is left out: their number varies from tick to tick.
            self.observation_space = spaces.Dict({
                "robot": spaces.Box(0, max(h, w), shape=(2,), dtype=_np.int64),
                "goal": spaces.Box(0, max(h, w), shape=(2,), dtype=_np.int64),
                "grid": spaces.Box(0, 1, shape=(h, w), dtype=_np.uint8),
            })

    def _observation(self):
        s = self.sim
        return {"robot": _np.array(s.robot_cell, dtype=_np.int64),
                "goal": _np.array(s.goal, dtype=_np.int64),
                "obstacles": s.obstacles, "grid": s.grid}

    def reset(self, seed=None, options=None):
        run = self._next_run
        if seed is not None:
            run = int(seed)
        if options and "run" in options:
            run = int(options["run"])
        self._next_run = run + 1
        self.run = run
        self.sim = Simulation(self.world, run=run, planner=self.planner)
        return self._observation(), {"run": run, "outcome": "running"}

    def step(self, action):
        outcome = self.sim.step((int(action[0]), int(action[1])))
        reward = 1.0 if outcome == "reached" else -1.0 if outcome == "crashed" else -0.001
        info = {"run": self.run, "outcome": outcome}
        if outcome != "running":
            info["record"] = self.sim.record
        return (self._observation(), reward, outcome in ("reached", "crashed"),
                outcome == "timeout", info)
