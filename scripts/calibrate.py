#!/usr/bin/env python3
"""Calibrates the shared parameters of the four paper worlds (docs/CALIBRATION.md).

A candidate is one value for each calibrated key. The driver writes temporary
copies of worlds/paper/*.yaml with the candidate, runs `dynav run` on them,
reads the eight failure rates (A and B in Tables I-IV) from summary.json and
scores them against the 95% Wilson intervals of the paper's 20-run figures.

  calibrate.py eval   [KEY=VALUE...] [--runs N] [--seeds 1,2,3]
  calibrate.py search [--runs N] [--trials T] [--seeds 1] [--around KEY=VALUE...]
  calibrate.py sensitivity [KEY=VALUE...] [--runs N] [--seeds 1,2,3]
  calibrate.py write  KEY=VALUE...        (puts the values into worlds/paper/)

KEY=VALUE pairs override the values now in worlds/paper/. Every result is also
appended as one JSON line to --log (default calibration.jsonl in the output
folder). Standard library only.
"""
import argparse
import json
import os
import random
import re
import subprocess
import sys
import tempfile

from study_stats import wilson

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER_DIR = os.path.join(ROOT, "worlds", "paper")
WORLDS = ["table1-sparse", "table2-fast-obstacles", "table3-fast-robot", "table4-dense"]
TABLES = ["I", "II", "III", "IV"]

# The paper's 20-run crash counts and the 95% Wilson intervals around them.
PAPER_CRASHES = {("I", "A"): 10, ("I", "B"): 1, ("II", "A"): 13, ("II", "B"): 12,
                 ("III", "A"): 7, ("III", "B"): 0, ("IV", "A"): 18, ("IV", "B"): 11}
PAPER_RUNS = 20

# The calibrated keys: where each lives in a world file, and the search grid.
OBSTACLE_KEYS = ["radius", "spawn_clearance"]
SHARED_PLANNER_KEYS = ["safety_margin", "sensing_radius"]
APF_KEYS = ["influence_radius", "repulsion_gain", "repulsion_radius", "opposite_discount"]
KEYS = OBSTACLE_KEYS + SHARED_PLANNER_KEYS + APF_KEYS
GRID = {
    "radius": [1.5, 2.5, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0],
    "spawn_clearance": [2.0, 3.0, 5.0, 8.0],
    "safety_margin": [0.0, 0.25, 0.5, 1.0],
    "sensing_radius": [3.0, 4.0, 6.0, 8.0, 10.0, 15.0, 20.0],
    "influence_radius": [6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 14.0, 16.0, 18.0],
    "repulsion_gain": [0.5, 1.0, 2.0, 4.0, 8.0, 16.0],
    "repulsion_radius": [2.0, 3.0, 4.0, 6.0, 8.0, 10.0],
    "opposite_discount": [0.15, 0.25, 0.35, 0.5, 0.75, 1.0],
}


TARGETS = {key: wilson(k, PAPER_RUNS) for key, k in PAPER_CRASHES.items()}


def read_world(name):
    with open(os.path.join(PAPER_DIR, name + ".yaml")) as f:
        return f.read()


def current_values():
    """The calibrated values now in table1-sparse.yaml."""
    text = read_world(WORLDS[0])
    values = {}
    values["radius"] = float(re.search(r"^  radius: ([0-9.eE+-]+)", text, re.M).group(1))
    for key in KEYS[1:]:
        values[key] = float(re.search(r"\b%s: ([0-9.eE+-]+)" % key, text).group(1))
    return values


def fmt(value):
    return repr(float(value)) if float(value) != int(value) else "%d.0" % int(value)


def substitute(text, values):
    """The world text with the calibrated keys set to values."""
    text, n = re.subn(r"^(  radius: )[0-9.eE+-]+", lambda m: m.group(1) + fmt(values["radius"]), text, flags=re.M)
    assert n == 1, "obstacles.radius not found"
    for key in KEYS[1:]:
        text, n = re.subn(r"\b(%s: )[0-9.eE+-]+" % key, lambda m: m.group(1) + fmt(values[key]), text)
        assert n >= 1, key + " not found"
    return text


def run_candidate(dynav, values, runs, seed, jobs, workdir):
    """The eight failure rates {(table, planner): (crashed, runs)} of one candidate and seed."""
    world_dir = tempfile.mkdtemp(prefix="worlds-", dir=workdir)
    out_dir = tempfile.mkdtemp(prefix="out-", dir=workdir)
    paths = []
    for name in WORLDS:
        path = os.path.join(world_dir, name + ".yaml")
        with open(path, "w") as f:
            f.write(substitute(read_world(name), values))
        paths.append(path)
    cmd = [dynav, "run"] + paths + ["--runs", str(runs), "--jobs", str(jobs), "--quiet", "--out", out_dir]
    if seed is not None:  # None: each world's own seed
        cmd += ["--seed", str(seed)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    rates = {}
    for name, table in zip(WORLDS, TABLES):
        with open(os.path.join(out_dir, name, "summary.json")) as f:
            summary = json.load(f)
        for p in summary["planners"]:
            rates[(table, p["planner"])] = (p["crashed"], p["runs"])
    subprocess.run(["rm", "-rf", world_dir, out_dir], check=True)
    return rates


def rate(rates, table, planner):
    k, n = rates[(table, planner)]
    return k / n


def orderings(rates):
    """The paper's orderings as (description, holds)."""
    r = lambda t, p: rate(rates, t, p)
    checks = [("B <= A in Table %s" % t, r(t, "B") <= r(t, "A")) for t in TABLES]
    checks += [("faster obstacles raise B: II > I", r("II", "B") > r("I", "B")),
               ("faster robot lowers A: III < I", r("III", "A") < r("I", "A")),
               ("ten obstacles raise A: IV > I", r("IV", "A") > r("I", "A")),
               ("ten obstacles raise B: IV > I", r("IV", "B") > r("I", "B"))]
    return checks


def distance(table, planner, value):
    """Distance of a rate from the middle of the paper's interval, in half-widths
    (1 = on the edge). An interval starting at 0 counts its lower half as centre."""
    lo, hi = TARGETS[(table, planner)]
    mid, half = (lo + hi) / 2, (hi - lo) / 2
    if lo == 0.0 and value <= mid:
        return 0.0
    return abs(value - mid) / half


def score(rates):
    """Worst distance over the eight rates, plus 1 per violated ordering."""
    worst = max(distance(t, p, rate(rates, t, p)) for (t, p) in TARGETS)
    return worst + sum(0 if ok else 1 for _, ok in orderings(rates))


def describe(rates):
    parts = []
    for t in TABLES:
        parts.append("%s A %.3f B %.3f" % (t, rate(rates, t, "A"), rate(rates, t, "B")))
    return " | ".join(parts)


class Evaluator:
    def __init__(self, args):
        self.args = args
        self.workdir = tempfile.mkdtemp(prefix="dynav-calib-")
        self.log_path = args.log or os.path.join(self.workdir, "calibration.jsonl")

    def evaluate(self, values, runs, seeds):
        """Per seed: rates and score; also logs each result."""
        results = []
        for seed in seeds:
            rates = run_candidate(self.args.dynav, values, runs, seed, self.args.jobs, self.workdir)
            s = score(rates)
            with open(self.log_path, "a") as f:
                f.write(json.dumps({"values": values, "runs": runs, "seed": seed, "score": s,
                                    "rates": {"%s%s" % k: v for k, v in rates.items()}}) + "\n")
            results.append((seed, rates, s))
        return results


def parse_values(pairs, base):
    values = dict(base)
    for pair in pairs:
        key, _, value = pair.partition("=")
        if key not in KEYS:
            sys.exit("unknown key %r; known: %s" % (key, ", ".join(KEYS)))
        values[key] = float(value)
    return values


def values_text(values):
    return " ".join("%s=%g" % (k, values[k]) for k in KEYS)


def markdown_rows(results):
    """One Markdown table row per seed: each rate with its Wilson interval, and the orderings."""
    cols = [(t, p) for t in TABLES for p in "AB"]
    lines = ["| seed | " + " | ".join("%s %s" % c for c in cols) + " | orderings |",
             "|---|" + "---|" * (len(cols) + 1)]
    for seed, rates, _ in results:
        cells = []
        for c in cols:
            k, n = rates[c]
            lo, hi = wilson(k, n)
            cells.append("%.3f [%.3f, %.3f]" % (k / n, lo, hi))
        held = sum(ok for _, ok in orderings(rates))
        lines.append("| %s | %s | %d/%d hold |" % ("world" if seed is None else seed, " | ".join(cells),
                                                   held, len(orderings(rates))))
    return "\n".join(lines)


def cmd_eval(ev, args):
    values = parse_values(args.values, current_values())
    print(values_text(values))
    results = ev.evaluate(values, args.runs, args.seeds)
    for seed, rates, s in results:
        print("seed %s  score %.3f  %s" % ("world" if seed is None else seed, s, describe(rates)))
        for (t, p) in sorted(TARGETS, key=lambda k: (TABLES.index(k[0]), k[1])):
            k, n = rates[(t, p)]
            lo, hi = wilson(k, n)
            plo, phi = TARGETS[(t, p)]
            inside = "inside" if plo <= k / n <= phi else "OUTSIDE"
            print("  %-3s %s %3d/%d = %.3f [%.3f, %.3f]  paper [%.2f, %.2f] %s"
                  % (t, p, k, n, k / n, lo, hi, plo, phi, inside))
        for text, ok in orderings(rates):
            print("  %-38s %s" % (text, "holds" if ok else "VIOLATED"))
    print(markdown_rows(results))


def neighbours(values, key):
    """The grid values one step below and above values[key]."""
    grid = sorted(set(GRID[key] + [values[key]]))
    i = grid.index(values[key])
    return [grid[j] for j in (i - 1, i + 1) if 0 <= j < len(grid)]


def cmd_search(ev, args):
    rng = random.Random(args.rng_seed)
    local = args.around is not None
    base = parse_values(args.values + (args.around or []), current_values())
    free = args.keys.split(",") if args.keys else KEYS
    best = []
    for trial in range(args.trials):
        if trial == 0:
            values = dict(base)
        elif local:
            # Local search: move one to three keys of the base one grid step.
            values = dict(base)
            for key in rng.sample(free, rng.randint(1, min(3, len(free)))):
                values[key] = rng.choice(neighbours(base, key))
        else:
            values = dict(base)
            for key in free:
                values[key] = rng.choice(GRID[key])
        results = ev.evaluate(values, args.runs, args.seeds)
        s = max(r[2] for r in results)
        best.append((s, values))
        best.sort(key=lambda b: b[0])
        print("%3d score %.3f  %s  %s" % (trial, s, values_text(values), describe(results[0][1])), flush=True)
    print("best:")
    for s, values in best[:args.show]:
        print("  %.3f  %s" % (s, values_text(values)))


def cmd_sensitivity(ev, args):
    values = parse_values(args.values, current_values())
    keys = args.keys.split(",") if args.keys else KEYS
    base = ev.evaluate(values, args.runs, args.seeds)
    mean = lambda results, t, p: sum(rate(r[1], t, p) for r in results) / len(results)
    cols = [(t, p) for t in TABLES for p in "AB"]
    print("| change | " + " | ".join("%s %s" % c for c in cols) + " |")
    print("|---|" + "---|" * len(cols))
    print("| chosen | " + " | ".join("%.3f" % mean(base, *c) for c in cols) + " |", flush=True)
    for key in keys:
        for v in neighbours(values, key):
            moved = dict(values)
            moved[key] = v
            results = ev.evaluate(moved, args.runs, args.seeds)
            print("| %s %g -> %g | " % (key, values[key], v)
                  + " | ".join("%+.3f" % (mean(results, *c) - mean(base, *c)) for c in cols) + " |",
                  flush=True)


def cmd_write(args):
    values = parse_values(args.values, current_values())
    for name in WORLDS:
        path = os.path.join(PAPER_DIR, name + ".yaml")
        text = substitute(read_world(name), values)
        with open(path, "w") as f:
            f.write(text)
    print("wrote " + values_text(values))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", choices=["eval", "search", "sensitivity", "write"])
    parser.add_argument("values", nargs="*", help="KEY=VALUE overrides")
    parser.add_argument("--dynav", default=os.path.join(ROOT, "build", "dynav"))
    parser.add_argument("--runs", type=int, default=500)
    parser.add_argument("--seeds", type=lambda s: [None if x == "world" else int(x) for x in s.split(",")],
                        default=[1, 2, 3], help="comma-separated; 'world' keeps each world's own seed")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--trials", type=int, default=50)
    parser.add_argument("--around", nargs="*", default=None,
                        help="search: local moves around these KEY=VALUE (or the current worlds when empty)")
    parser.add_argument("--keys", help="comma-separated keys to vary (search, sensitivity)")
    parser.add_argument("--grid", nargs="*", default=[],
                        help="search: KEY=V1,V2,... replaces that key's grid")
    parser.add_argument("--show", type=int, default=10)
    parser.add_argument("--rng-seed", type=int, default=1)
    parser.add_argument("--log", help="JSON-lines log of every evaluation")
    args = parser.parse_args()
    if args.command == "write":
        return cmd_write(args)
    for pair in args.grid:
        key, _, listed = pair.partition("=")
        if key not in KEYS:
            sys.exit("unknown key %r" % key)
        GRID[key] = [float(v) for v in listed.split(",")]
    ev = Evaluator(args)
    {"eval": cmd_eval, "search": cmd_search, "sensitivity": cmd_sensitivity}[args.command](ev, args)
    print("log: " + ev.log_path, file=sys.stderr)


if __name__ == "__main__":
    main()
