#!/usr/bin/env python3
"""Tables of the kinematics study (scripts/kinematics_study.sh).

usage: kinematics_study_report.py OUT RUNS

Reads OUT/WORLD/runs.csv of each world of worlds/kinematics/ that the study
ran (and OUT/times.csv, the wall times) and writes docs/KINEMATICS.md: per
world and planner the crash rate with its 95 % Wilson interval, time outs,
invalid runs, time to goal and path length (means over reached runs) and,
when runs.csv has a jerk column, the mean jerk; then the issue's two
checks: run by run, the runs in which some planner reached the goal and O
did not, and C's crash rate against 1.2 x O's + 0.02. A world not (yet) run
is listed as such.
"""
import csv
import math
import os
import sys

from study_stats import wilson

# (name, paper world, what differs), in the study's order of cost.
PAPER = {
    "table1": ("worlds/paper/table1-sparse.yaml", "5 obstacles at max speed 1, robot max_speed 1"),
    "table2": ("worlds/paper/table2-fast-obstacles.yaml", "5 obstacles at max speed 2, robot max_speed 1"),
    "table3": ("worlds/paper/table3-fast-robot.yaml", "5 obstacles at max speed 1, robot max_speed 2"),
    "table4": ("worlds/paper/table4-dense.yaml", "10 obstacles at max speed 1, robot max_speed 1"),
}
MODELS = ["holonomic", "unicycle"]
WORLDS = ["%s-%s" % (t, m) for t in PAPER for m in MODELS]
ORDER = ["A", "B", "orca", "sf", "dwa", "C", "O"]
# Wall seconds of `nice -n 10 dynav run WORLD --runs 20 --jobs 2` on the
# shared 2-core machine of 2026-12-18 (another build running), measured
# with /usr/bin/time to choose the study's order; table1's from
# docs/MODEL.md's 200-run times (41 s and 133 s) over ten.
COST_20 = {"table3-holonomic": 2.6, "table3-unicycle": 4.6, "table1-holonomic": 4.1,
           "table2-holonomic": 4.7, "table4-holonomic": 8.7, "table1-unicycle": 13.3,
           "table2-unicycle": 19.6, "table4-unicycle": 28.7}


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def read_runs(path):
    """({planner: {run: row}} in ORDER, the csv's columns)."""
    planners = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        for row in reader:
            planners.setdefault(row["planner"], {})[int(row["run"])] = row
        columns = reader.fieldnames or []
    rank = {name: i for i, name in enumerate(ORDER)}
    ordered = dict(sorted(planners.items(), key=lambda item: (rank.get(item[0], len(ORDER)), item[0])))
    return ordered, columns


def jerk_column(columns):
    """The runs.csv column of the mean absolute jerk, if there is one."""
    names = [c for c in columns if "jerk" in c.lower()]
    return names[0] if names else None


def number(value):
    try:
        x = float(value)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def stats(runs):
    rows = list(runs.values())
    n = len(rows)
    crashed = sum(r["outcome"] == "crashed" for r in rows)
    return n, crashed, [r for r in rows if r["outcome"] == "reached"], rows


def planner_row(name, runs, jerk):
    n, crashed, reached, rows = stats(runs)
    timeouts = sum(r["outcome"] == "timeout" for r in rows)
    invalid = sum(r["outcome"] == "invalid" for r in rows)
    lo, hi = wilson(crashed, n)
    to_goal = mean([float(r["ticks_to_goal"]) for r in reached])
    length = mean([float(r["distance"]) for r in reached])
    cells = [name, "%d" % len(reached), "%.3f [%.3f, %.3f]" % (crashed / n, lo, hi),
             "%d" % timeouts, "%d" % invalid,
             "%.1f" % to_goal if reached else "-", "%.2f" % length if reached else "-"]
    if jerk:
        values = [x for x in (number(r[jerk]) for r in reached) if x is not None]
        cells.append("%.4f" % mean(values) if values else "-")
    return "| " + " | ".join(cells) + " |"


def readme_row(world, planners, jerk):
    """The README's row of world: crash rate / time to goal / jerk per planner."""
    cells = [world]
    for name in ORDER:
        if name not in planners:
            cells.append("-")
            continue
        n, crashed, reached, _ = stats(planners[name])
        to_goal = "%.0f" % mean([float(r["ticks_to_goal"]) for r in reached]) if reached else "-"
        values = [x for x in (number(r[jerk]) for r in reached) if x is not None] if jerk else []
        cells.append("%.3f / %s / %s" % (crashed / n, to_goal, "%.4f" % mean(values) if values else "-"))
    return "| " + " | ".join(cells) + " |"


def oracle_exceptions(planners):
    """Runs in which some planner reached the goal and O did not: {run: [planners]}."""
    out = {}
    oracle = planners["O"]
    for name, runs in planners.items():
        if name == "O":
            continue
        for run, row in runs.items():
            if row["outcome"] == "reached" and oracle[run]["outcome"] != "reached":
                out.setdefault(run, []).append(name)
    return out


def read_times(out):
    times = {}
    path = os.path.join(out, "times.csv")
    if os.path.exists(path):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                times[row["world"]] = (int(row["runs"]), float(row["wall_seconds"]))
    return times


def main():
    out, runs = sys.argv[1], sys.argv[2]
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    times = read_times(out)
    results = {}
    for world in WORLDS:
        path = os.path.join(out, world, "runs.csv")
        if os.path.exists(path):
            results[world] = read_runs(path)
    missing = [w for w in WORLDS if w not in results]
    any_jerk = any(jerk_column(cols) for _, cols in results.values())

    doc = ["# Continuous robots on the paper worlds (issue 23)", "",
           "Generated by `bash scripts/kinematics_study.sh build/dynav %s`: the eight" % runs,
           "worlds of worlds/kinematics/, each of the paper's four worlds",
           "(worlds/paper/, same seed, arena and obstacles) with a holonomic and with a",
           "unicycle robot (`max_accel` 0.5; unicycle `max_omega` 1, `max_alpha` 0.5;",
           "`max_speed` the paper world's: 2 in Table III's, else 1; docs/MODEL.md,",
           "\"Continuous robots\"), every planner they list, %s runs each" % runs,
           "(`dynav run WORLD --runs %s --jobs 2`). A run's obstacles are the same" % runs,
           "for every planner, so the checks below compare planners run by run.", "",
           "Columns: *reached* runs; *crash rate*, crashed runs over all runs with its",
           "95 % Wilson interval; *timeouts* and *invalid* runs; *time to goal*, mean",
           "`ticks_to_goal` over reached runs; *path length*, mean `distance` over",
           "reached runs (the length of the robot's path)."]
    if any_jerk:
        doc[-1] += " *jerk*: runs.csv's jerk column (docs/STATISTICS.md), mean over reached runs."
    else:
        doc += ["", "**Jerk is not yet measured**: the runs.csv files of this study have no",
                "jerk column (issue 23's metrics for continuous robots are being added);",
                "the report shows it once runs.csv carries one and the study is rerun."]
    doc += ["", "**Cost.** 20 runs of each world, `nice -n 10 dynav run WORLD --runs 20 --jobs 2`",
            "on the shared 2-core machine (wall seconds; table1's are a tenth of its 200-run",
            "times in docs/MODEL.md): " + ", ".join("%s %.1f" % (w, COST_20[w]) for w in sorted(COST_20, key=COST_20.get)) + ".",
            "A unicycle world costs 1.6 to 4 times its holonomic twin (C and O's lattice",
            "has headings; the most in the dense Table IV); the script runs them cheapest",
            "first unless KINEMATICS_STUDY_WORLDS gives another order, and the wall times",
            "below are in the order this study ran them."]
    if times:
        doc += ["Wall times at the study's runs: " +
                ", ".join("%s %.0f s (%d runs)" % (w, t, n) for w, (n, t) in times.items()) +
                "; %.0f s in all." % sum(t for _, t in times.values())]
    notes = os.path.join(out, "notes.md")
    if os.path.exists(notes):  # rows replaced since by scripts/study_splice.py
        with open(notes) as f:
            doc += ["", "**Rows rerun since** (scripts/study_splice.py; the wall times above are the",
                    "whole study's first run):", ""] + f.read().rstrip("\n").split("\n")
    doc.append("")
    if missing:
        doc += ["**Not yet run at %s runs**: %s. They have no section below;" % (runs, ", ".join(missing)),
                "the same command with the same OUT runs them (worlds whose runs.csv is",
                "already there are kept), or `KINEMATICS_STUDY_WORLDS=\"%s\"`" % " ".join(missing),
                "before it names them.", ""]

    summary = ["## The issue's checks", "",
               "| world | runs | runs O missed that another reached | C crash rate | O crash rate | 1.2 x O + 0.02 | C within |",
               "|---|---|---|---|---|---|---|"]
    sections = []
    fails_o, fails_c, passes = [], [], []
    for world in WORLDS:
        table, model = world.split("-")
        paper, what = PAPER[table]
        if world not in results:
            summary.append("| %s | not yet run | | | | | |" % world)
            continue
        planners, columns = results[world]
        jerk = jerk_column(columns)
        n = len(next(iter(planners.values())))
        header = "| planner | reached | crash rate [95 %] | timeouts | invalid | time to goal | path length |"
        rule = "|---|---|---|---|---|---|---|"
        if jerk:
            header += " jerk |"
            rule += "---|"
        sec = ["## %s" % world, "",
               "`worlds/kinematics/%s.yaml`: %s's world (%s), %s robot; %d runs." % (world, paper, what, model, n)]
        if world in times:
            sec[-1] += " Wall time %.0f s (%d runs, `--jobs 2`, nice 10, shared 2-core machine)." % (times[world][1], times[world][0])
        if table == "table3":
            sec += ["", "orca and sf keep their default desired speed, 1 (`preferred_speed`, `v0`;",
                    "docs/WORLD_FORMAT.md) as in the other worlds, so here they travel at half the",
                    "robot's `max_speed` 2 and take about twice the time to goal of the others."]
        sec += ["", header, rule]
        sec += [planner_row(name, r, jerk) for name, r in planners.items()]
        sec.append("")
        row = [world, "%d" % n]
        if "O" in planners:
            exceptions = oracle_exceptions(planners)
            sec.append("Runs in which some planner reached the goal and O did not: **%d**." % len(exceptions))
            for run, names in sorted(exceptions.items()):
                sec.append("- run %d: %s reached, O %s" % (run, ", ".join(names), planners["O"][run]["outcome"]))
            row.append("%d" % len(exceptions))
            if exceptions:
                fails_o.append("%s (%d run%s)" % (world, len(exceptions), "" if len(exceptions) == 1 else "s"))
        else:
            row.append("no O")
        if "C" in planners and "O" in planners:
            nc, cc, _, _ = stats(planners["C"])
            no, co, _, _ = stats(planners["O"])
            c, o = cc / nc, co / no
            bound = 1.2 * o + 0.02
            ok = c <= bound + 1e-12
            sec.append("C's crash rate %.3f against 1.2 x O's (%.3f) + 0.02 = %.3f: %s." %
                       (c, o, bound, "within" if ok else "**above**"))
            row += ["%.3f" % c, "%.3f" % o, "%.3f" % bound, "yes" if ok else "**no**"]
            if not ok:
                fails_c.append("%s (C %d of %d crashed, O %d)" % (world, cc, nc, co))
            elif not oracle_exceptions(planners):
                passes.append(world)
        sec.append("")
        summary.append("| " + " | ".join(row) + " |")
        sections += sec
    ran = [w for w in WORLDS if w in results]
    summary += ["", "**Against the issue's Done-when** (%d of 8 worlds run): both checks hold in %s." %
                (len(ran), ", ".join(passes) if passes else "none")]
    if fails_o:
        summary.append("O does not reach the goal wherever another planner does in " + "; ".join(fails_o) + ".")
    if fails_c:
        summary.append("C's crash rate is above 1.2 x O's + 0.02 in " + "; ".join(fails_c) + ".")
    summary += ["", "O's bound here is the state lattice's (docs/MODEL.md, \"Continuous robots:",
                "the state lattice\"): O plans only lattice controls, one per tick, and when",
                "its exact search runs out of budget it plays C's search over the true",
                "future. So a run in which another planner reaches the goal and O does not",
                "is possible (a command off the lattice, or O's fallback), and each such run",
                "is listed under its world. A crash rate of 0 for O makes the second check",
                "C <= 0.02."]
    doc += summary + [""] + sections
    # The README's table ("Continuous robots"), for pasting there.
    print("README rows (world | " + " | ".join(ORDER) + "):")
    for world, (planners, columns) in results.items():
        print(readme_row(world, planners, jerk_column(columns)))
    with open(os.path.join(root, "docs", "KINEMATICS.md"), "w") as f:
        f.write("\n".join(doc))
    print("wrote docs/KINEMATICS.md")


if __name__ == "__main__":
    main()
