#!/usr/bin/env python3
"""Replace some planners' rows of a study by a newer run of those planners.

usage: study_splice.py STUDY NEWER PLANNERS NOTE

For each WORLD folder of NEWER holding a runs.csv, the rows of the planners
named (comma-separated) in STUDY/WORLD/runs.csv are replaced by NEWER's
rows of the same planners, run for run; the other planners' rows stay as
they are, and so does the file's row order. This is sound because a run's
record does not depend on which other planners share the batch (the
obstacle course is the run's own: PairingTest.ASharedCourseChangesNoRecord),
so rerunning only the planners a change touched gives the rows a full rerun
would. NEWER must hold the same runs of those planners as STUDY; a
counter column it lacks (no planner of its batch counts it) is 0 there, as
runs.csv writes it for a planner that does not count it. NOTE (one
line: the change and the command that made NEWER) is appended to
STUDY/notes.md, which the study reports print under their header.
"""
import csv
import os
import sys


def read(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def splice(study, newer, planners):
    """Replaces the rows; returns {world: rows replaced}."""
    replaced = {}
    for world in sorted(os.listdir(newer)):
        source = os.path.join(newer, world, "runs.csv")
        target = os.path.join(study, world, "runs.csv")
        if not os.path.isfile(source):
            continue
        if not os.path.isfile(target):
            sys.exit("study_splice: %s has no runs.csv for world %s" % (study, world))
        columns, rows = read(target)
        new_columns, new_rows = read(source)
        # A planner's counter column (e.g. B's repulsion_ticks) is written
        # only when a planner of the batch counts it, as 0 for the others.
        missing = [c for c in columns if c not in new_columns]
        if [c for c in new_columns if c not in columns] or [c for c in new_columns if c in columns] != \
                [c for c in columns if c in new_columns]:
            sys.exit("study_splice: %s has columns %s does not have, or in another order" % (source, target))
        for r in new_rows:
            for c in missing:
                r[c] = "0"
        fresh = {(r["planner"], r["run"]): r for r in new_rows if r["planner"] in planners}
        old = {(r["planner"], r["run"]) for r in rows if r["planner"] in planners}
        if set(fresh) != old:
            sys.exit("study_splice: %s does not hold the runs of %s that %s holds" % (source, ",".join(planners), target))
        rows = [fresh.get((r["planner"], r["run"]), r) for r in rows]
        temporary = target + ".splice"
        with open(temporary, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)
        os.replace(temporary, target)
        replaced[world] = len(fresh)
    return replaced


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    study, newer, planners, note = sys.argv[1], sys.argv[2], sys.argv[3].split(","), sys.argv[4]
    replaced = splice(study, newer, planners)
    if not replaced:
        sys.exit("study_splice: %s holds no WORLD/runs.csv" % newer)
    with open(os.path.join(study, "notes.md"), "a") as f:
        f.write("- %s: the rows of %s in %s (%s rows) are from a newer run. %s\n" %
                (os.path.basename(os.path.normpath(newer)), ", ".join(planners), ", ".join(replaced),
                 sum(replaced.values()), note))
    for world, n in replaced.items():
        print("%s: %d rows of %s replaced" % (world, n, ",".join(planners)))


if __name__ == "__main__":
    main()
