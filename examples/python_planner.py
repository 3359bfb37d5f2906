"""A planner of one's own in Python (docs/EMBEDDING.md): every tick, of the
moves within max_speed, the one that ends nearest the goal on a cell the grid
leaves free and clear of where each sensed obstacle will be one tick on;
(0, 0) when there is none.

    PYTHONPATH=build/python /usr/bin/python3 examples/python_planner.py [WORLD] [RUNS]
"""
import math
import sys

import dynav

CLEARANCE = 1.0  # robot radius plus a margin, arena units


def lookahead(sim):
    x, y = sim.robot_cell
    grid = sim.grid
    ahead = [(ox + vx, oy + vy, r + CLEARANCE) for ox, oy, vx, vy, r, _ in sim.obstacles]
    best, move = math.inf, (0, 0)
    for dx in range(-sim.max_speed, sim.max_speed + 1):
        for dy in range(-sim.max_speed, sim.max_speed + 1):
            cx, cy = x + dx, y + dy
            if not (0 <= cy < grid.shape[0] and 0 <= cx < grid.shape[1]) or grid[cy, cx]:
                continue
            if any(math.hypot(cx + 0.5 - ox, cy + 0.5 - oy) < reach for ox, oy, reach in ahead):
                continue
            d = math.hypot(sim.goal[0] - cx, sim.goal[1] - cy)
            if d < best:
                best, move = d, (dx, dy)
    return move


def main():
    world = dynav.load_world(sys.argv[1] if len(sys.argv) > 1 else "worlds/paper/table1-sparse.yaml")
    rows = dynav.run(world, lookahead, runs=int(sys.argv[2]) if len(sys.argv) > 2 else 20)
    for outcome in ("reached", "crashed", "timeout"):
        print("%s: %d" % (outcome, sum(r["outcome"] == outcome for r in rows)))


if __name__ == "__main__":
    main()
