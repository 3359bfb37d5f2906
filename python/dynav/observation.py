"""The observation space of one dynav run (Env) and its batch (VectorEnv)."""
import numpy as np

from .spaces import Box, Dict, MultiDiscrete

OBSTACLE_COLUMNS = ("x", "y", "vx", "vy", "radius", "id")


def single_spaces(core):
    """(observation_space, action_space) of one env of the VectorSim core."""
    w, h, k, v = core.width, core.height, core.max_obstacles, core.max_speed
    cell_high = np.array([w - 1, h - 1], dtype=np.int64)
    # Obstacle rows: positions and velocities unbounded (Box2D may bounce an
    # obstacle past max_speed for a moment), radius >= 0, id in [-1, k-1]
    # where -1 marks a padding row (fewer than k obstacles sensed).
    low = np.full((k, 6), -np.inf)
    high = np.full((k, 6), np.inf)
    # A lidar's ids are its tracks' (docs/MODEL.md, "The lidar's estimate"),
    # numbered on as tracks start: unbounded above.
    beams = core.scan_beams
    low[:, 4], low[:, 5], high[:, 5] = 0.0, -1.0, (np.inf if beams > 0 else k - 1)
    spaces = {
        "robot": Box(0, cell_high, shape=(2,), dtype=np.int64),
        "goal": Box(0, cell_high, shape=(2,), dtype=np.int64),
        "obstacles": Box(low, high, shape=(k, 6), dtype=np.float64),
        "grid": Box(0, 1, shape=(h, w), dtype=np.uint8),
    }
    if beams > 0:
        # One range per beam, in the beams' order (counter-clockwise from
        # beam 0); the range itself where nothing returned.
        spaces["scan"] = Box(0.0, core.scan_range, shape=(beams,), dtype=np.float64)
    if core.model == "grid":
        observation = Dict(spaces)
        action = MultiDiscrete([2 * v + 1, 2 * v + 1], dtype=np.int64, start=[-v, -v])
        return observation, action
    # A continuous robot: its pose (x, y inside the arena; heading in
    # [-pi, pi], a unicycle's, 0 for a holonomic robot) and its last command,
    # the model's pair, which bounds what the next can be (max_accel). The
    # action is that pair; the env plays the reachable command nearest it.
    high = np.array(core.command_high, dtype=np.float64)
    spaces["pose"] = Box(np.array([0.0, 0.0, -np.pi]), np.array([float(w), float(h), np.pi]), shape=(3,),
                         dtype=np.float64)
    spaces["command"] = Box(-high, high, shape=(2,), dtype=np.float64)
    return Dict(spaces), Box(-high, high, shape=(2,), dtype=np.float64)


def batch_spaces(observation, action, n):
    """The spaces of n stacked envs, as gymnasium.vector.utils.batch_space."""
    def box(space):
        return Box(np.broadcast_to(space.low, (n,) + space.shape), np.broadcast_to(space.high, (n,) + space.shape),
                   shape=(n,) + space.shape, dtype=space.dtype)
    batched = Dict({key: box(space) for key, space in observation.spaces.items()})
    if isinstance(action, Box):
        return batched, box(action)
    actions = MultiDiscrete(np.tile(action.nvec, (n, 1)), dtype=np.int64, start=np.tile(action.start, (n, 1)))
    return batched, actions
