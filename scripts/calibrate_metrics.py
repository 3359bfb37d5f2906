#!/usr/bin/env python3
"""Calibrates algorithm B on every metric the paper publishes (docs/CALIBRATION.md,
"B on every published metric").

A candidate is a reading (B's switches: search, opposite_cost, opposite_of,
repulsion, shade, and obstacles.speed) plus values of B's four numeric keys.
The driver writes temporary copies of worlds/paper/ with the candidate, runs
`dynav paper --no-figures`, and reads every metric's p-value from its
summary.json. Only B's keys change: A and the shared world values stay as
they are (A already matches the paper on every metric).

  calibrate_metrics.py eval   [KEY=VALUE...] [--tables I,IV] [--runs N] [--seeds 7]
  calibrate_metrics.py search [KEY=V1,V2,...] --trials T [--tables I,IV] [--runs N] [--seeds 7]
  calibrate_metrics.py write  KEY=VALUE...     (puts the candidate into worlds/paper/)

Fitting uses Tables I and IV and seeds other than the confirmation seeds
(CONFIRMATION_SEEDS below, fixed before any fit); `search` refuses them.
Every evaluation is appended to --log (default docs/calibration/candidates.csv).
Standard library only.
"""
import argparse
import csv
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER_DIR = os.path.join(ROOT, "worlds", "paper")
WORLDS = {"I": "table1-sparse", "II": "table2-fast-obstacles", "III": "table3-fast-robot", "IV": "table4-dense"}
# Fixed before fitting (docs/CALIBRATION.md); never used by `search`.
CONFIRMATION_SEEDS = [101, 102, 103]
CONSISTENT_P = 0.002
SWITCHES = {"search": ["grid", "local"], "opposite_cost": ["raise", "lower"], "opposite_of": ["threat", "path"],
            "repulsion": ["cost", "force"], "shade": ["scope", "disk"], "local_moves": ["all", "eight"],
            "speed": ["fixed", "uniform"]}
NUMBERS = ["influence_radius", "repulsion_gain", "repulsion_radius", "opposite_discount"]
B_KEYS = ["search", "opposite_cost", "opposite_of", "repulsion", "shade", "local_moves"]
LOG_FIELDS = (["time", "phase", "tables", "runs", "seed"] + list(SWITCHES) + NUMBERS +
              ["tested", "consistent", "min_p", "worst", "score", "orderings_violated", "pvalues"])


def read(name):
    with open(os.path.join(PAPER_DIR, name + ".yaml")) as f:
        return f.read()


def current():
    """The candidate now in worlds/paper/ (Table I's file)."""
    text = read(WORLDS["I"])
    b = re.search(r"^  B: \{(type: astar-apf.*?)\}", text, re.M | re.S).group(1)
    values = {}
    for key in NUMBERS:
        values[key] = float(re.search(r"\b%s: ([0-9.eE+-]+)" % key, b).group(1))
    for key in B_KEYS:
        m = re.search(r"\b%s: ([a-z]+)" % key, b)
        values[key] = m.group(1) if m else SWITCHES[key][0]
    values["speed"] = re.search(r"^  speed: ([a-z]+)", text, re.M).group(1)
    return values


def fmt(v):
    return "%g" % v if float(v) != int(v) else "%d.0" % int(v)


def substitute(text, values):
    """The world text with B's line and obstacles.speed set to values."""
    b = ("  B: {type: astar-apf, safety_margin: 0.0, sensing_radius: 15.0, influence_radius: %s,\n"
         "      repulsion_gain: %s, repulsion_radius: %s, opposite_discount: %s,\n"
         "      search: %s, opposite_cost: %s, opposite_of: %s, repulsion: %s, shade: %s,\n"
         "      local_moves: %s}"
         % tuple([fmt(values[k]) for k in NUMBERS] + [values[k] for k in B_KEYS]))
    text, n = re.subn(r"^  B: \{type: astar-apf.*?\}", lambda m: b, text, flags=re.M | re.S)
    assert n == 1, "planner B not found"
    text, n = re.subn(r"^(  speed: )[a-z]+", lambda m: m.group(1) + values["speed"], text, flags=re.M)
    assert n == 1, "obstacles.speed not found"
    return text


def run(dynav, values, tables, runs, seed, jobs, workdir):
    """summary.json of `dynav paper` for the candidate."""
    worlds = tempfile.mkdtemp(prefix="worlds-", dir=workdir)
    out = tempfile.mkdtemp(prefix="out-", dir=workdir)
    for t in tables:
        with open(os.path.join(worlds, WORLDS[t] + ".yaml"), "w") as f:
            f.write(substitute(read(WORLDS[t]), values))
    shutil.copy(os.path.join(PAPER_DIR, "paper_runs.csv"), worlds)
    cmd = ["nice", dynav, "paper", "--no-figures", "--quiet", "--runs", str(runs), "--jobs", str(jobs),
           "--worlds", worlds, "--out", out]
    if seed is not None:
        cmd += ["--seed", str(seed)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    shutil.rmtree(worlds)
    shutil.rmtree(out)
    return summary


def judge(summary):
    """(tested, consistent, min p, worst metric, score, orderings violated, p-values)."""
    pvalues = {}
    for table in summary["tables"]:
        for m in table["metrics"]:
            if m["p"] is not None:
                pvalues["%s.%s.%s" % (table["table"], m["planner"], m["key"])] = m["p"]
    tested = len(pvalues)
    consistent = sum(p >= CONSISTENT_P for p in pvalues.values())
    worst = min(pvalues, key=lambda k: pvalues[k])
    violated = sum(not o["holds"] for o in summary["orderings"])
    # Lower is better: -log10 of every p below 0.05, and 3 per violated ordering.
    score = sum(max(0.0, math.log10(0.05 / max(p, 1e-5))) for p in pvalues.values()) + 3 * violated
    return tested, consistent, pvalues[worst], worst, score, violated, pvalues


def evaluate(args, values, phase):
    results = []
    for seed in args.seeds:
        summary = run(args.dynav, values, args.tables, args.runs, seed, args.jobs, args.workdir)
        tested, consistent, min_p, worst, score, violated, pvalues = judge(summary)
        row = dict(values)
        row.update(time=subprocess.run(["date", "-u", "+%FT%TZ"], capture_output=True, text=True).stdout.strip(),
                   phase=phase, tables="+".join(args.tables), runs=args.runs,
                   seed="world" if seed is None else seed, tested=tested, consistent=consistent,
                   min_p="%.3g" % min_p, worst=worst, score="%.3f" % score, orderings_violated=violated,
                   pvalues=";".join("%s=%.3g" % kv for kv in sorted(pvalues.items())))
        new = not os.path.exists(args.log)
        with open(args.log, "a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=LOG_FIELDS)
            if new:
                w.writeheader()
            w.writerow(row)
        results.append((seed, summary, tested, consistent, min_p, worst, score, violated))
    return results


def describe(values):
    return " ".join("%s=%s" % (k, fmt(values[k]) if k in NUMBERS else values[k]) for k in list(SWITCHES) + NUMBERS)


def parse(pairs, base, lists=False):
    values = dict(base)
    grid = {}
    for pair in pairs:
        key, _, value = pair.partition("=")
        if key not in SWITCHES and key not in NUMBERS:
            sys.exit("unknown key %r" % key)
        items = value.split(",")
        for v in items:
            if key in SWITCHES and v not in SWITCHES[key]:
                sys.exit("%s is one of %s" % (key, ", ".join(SWITCHES[key])))
        conv = [float(v) if key in NUMBERS else v for v in items]
        if lists:
            grid[key] = conv
        else:
            values[key] = conv[0]
    return (values, grid) if lists else values


def cmd_eval(args):
    values = parse(args.values, current())
    print(describe(values))
    for seed, summary, tested, consistent, min_p, worst, score, violated in evaluate(args, values, args.phase):
        print("seed %s: %d/%d consistent, min p %.3g (%s), score %.2f, %d orderings violated"
              % ("world" if seed is None else seed, consistent, tested, min_p, worst, score, violated))
        for table in summary["tables"]:
            for m in table["metrics"]:
                if m["p"] is not None and m["p"] < CONSISTENT_P:
                    print("   %-3s %-4s %-38s paper %8.3f dynav %8.3f p %.2g"
                          % (table["table"], m["planner"], m["metric"], m["paper"], m["dynav"], m["p"]))


def cmd_search(args):
    if any(s in CONFIRMATION_SEEDS for s in args.seeds):
        sys.exit("seeds %s are the confirmation seeds; fit on others" % CONFIRMATION_SEEDS)
    base, grid = parse(args.values, current(), lists=True)
    rng = random.Random(args.rng_seed)
    best = []
    for trial in range(args.trials):
        values = dict(base)
        for key, choices in grid.items():
            values[key] = choices[0] if trial == 0 else rng.choice(choices)
        res = evaluate(args, values, args.phase)
        score = max(r[6] for r in res)
        consistent = min(r[3] for r in res)
        best.append((score, consistent, values))
        best.sort(key=lambda b: b[0])
        print("%3d score %7.2f consistent %2d/%d  %s" % (trial, score, consistent, res[0][2], describe(values)),
              flush=True)
    print("best:")
    for score, consistent, values in best[:args.show]:
        print("  %7.2f %2d  %s" % (score, consistent, describe(values)))


def cmd_write(args):
    values = parse(args.values, current())
    for name in WORLDS.values():
        text = substitute(read(name), values)
        with open(os.path.join(PAPER_DIR, name + ".yaml"), "w") as f:
            f.write(text)
    print("wrote " + describe(values))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=["eval", "search", "write"])
    p.add_argument("values", nargs="*", help="KEY=VALUE (search: KEY=V1,V2,...)")
    p.add_argument("--dynav", default=os.path.join(ROOT, "build", "dynav"))
    p.add_argument("--tables", type=lambda s: s.split(","), default=["I", "IV"])
    p.add_argument("--runs", type=int, default=200)
    p.add_argument("--seeds", type=lambda s: [None if x == "world" else int(x) for x in s.split(",")], default=[7])
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--trials", type=int, default=20)
    p.add_argument("--rng-seed", type=int, default=1)
    p.add_argument("--show", type=int, default=8)
    p.add_argument("--phase", default="manual", help="a label for the log")
    p.add_argument("--log", default=os.path.join(ROOT, "docs", "calibration", "candidates.csv"))
    args = p.parse_args()
    if args.command == "write":
        return cmd_write(args)
    args.workdir = tempfile.mkdtemp(prefix="dynav-calib-")
    try:
        {"eval": cmd_eval, "search": cmd_search}[args.command](args)
    finally:
        shutil.rmtree(args.workdir, ignore_errors=True)


if __name__ == "__main__":
    main()
