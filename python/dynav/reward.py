"""The reward of dynav.Env and dynav.VectorEnv, computed in C++
(python/vector_sim.h, RewardDef) from these numbers."""
from dataclasses import dataclass, asdict


@dataclass(frozen=True)
class Reward:
    """Per played tick: `reached` on the tick that reaches the goal, `crashed`
    on the tick that crashes, `tick` on every other tick (the one that times
    out included); plus, on every tick, `progress` times the decrease of the
    robot's distance to the goal in cells (0: no shaping). The defaults are
    +1, -1, -0.001 and 0."""
    reached: float = 1.0
    crashed: float = -1.0
    tick: float = -0.001
    progress: float = 0.0

    def as_kwargs(self):
        return asdict(self)
