#!/usr/bin/python3
"""Plots of a dynav sweep (called by `dynav sweep`; docs/SWEEPS.md).

usage: sweep_plots.py SWEEP_CSV OUT_DIR [--title TEXT]

Reads sweep.csv (the varied keys are the columns before `planner`) and
writes, as PNG and SVG into OUT_DIR:
  crash-rate-KEY   crash rate against the first varied key, one line and
                   95 % Wilson band per planner (and per value of the other
                   keys), the paper's rate with its 20-run interval where
                   the sweep passes through a paper world;
  heatmap-PLANNER  for two or more keys, the crash rate over the first two
                   (the others at their first value).
The output is byte-identical for the same sweep.csv and matplotlib.
"""
import argparse
import csv
import itertools
import os
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "dynav"  # stable element ids in SVG
matplotlib.rcParams["path.simplify"] = False
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
# One marker per planner, so that lines which coincide (C and O both at 0)
# stay apart by shape as well as by their sideways offset.
MARKERS = ["o", "s", "^", "D", "v", "P"]


def read_rows(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [dict(zip(header, r)) for r in reader]
    keys = header[: header.index("planner")]
    return keys, rows


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def axis_values(rows, key):
    """The key's values in sweep order, and their x positions."""
    values = list(dict.fromkeys(r[key] for r in rows))
    numbers = [as_number(v) for v in values]
    numeric = all(n is not None for n in numbers)
    return values, ({v: n for v, n in zip(values, numbers)} if numeric else {v: i for i, v in enumerate(values)}), numeric


def save(fig, out_dir, name):
    for ext, meta in (("png", {"Software": None}), ("svg", {"Date": None})):
        fig.savefig(os.path.join(out_dir, name + "." + ext), dpi=110, metadata=meta)
    plt.close(fig)


def safe(text):
    return "".join(c if c.isalnum() or c in "._-" else "-" for c in text)


def planner_offsets(count, xs_all):
    """Each planner's sideways offset along x, centred on 0: planners' lines
    drawn side by side, so that equal rates (two planners at 0) do not hide
    one another; the spacing is 1.2 % of the x range."""
    step = 0.012 * ((xs_all[-1] - xs_all[0]) or 1.0)
    return [step * (i - (count - 1) / 2.0) for i in range(count)]


def draw_lines(ax, rows, key, x_of, colour, label, nudge, marker="o", width=1.5):
    """One line and Wilson band, and the paper's points, for rows of one group,
    drawn nudge to the side of their x."""
    rows = sorted(rows, key=lambda r: x_of[r[key]])
    xs = [x_of[r[key]] + nudge for r in rows]
    ax.plot(xs, [float(r["crash_rate"]) for r in rows], "-", color=colour, marker=marker, markersize=3.5,
            linewidth=width, label=label)
    ax.fill_between(xs, [float(r["crash_lo"]) for r in rows], [float(r["crash_hi"]) for r in rows],
                    color=colour, alpha=0.15, linewidth=0)
    points = 0
    for r in rows:
        if not r["paper_crash_rate"]:
            continue
        rate = float(r["paper_crash_rate"])
        err = [[rate - float(r["paper_crash_lo"])], [float(r["paper_crash_hi"]) - rate]]
        x = x_of[r[key]] + nudge
        ax.errorbar([x], [rate], yerr=err, fmt="D", color=colour, markerfacecolor="white", markersize=7, capsize=4,
                    label=None if points else "paper, " + label + " (20 runs)")
        ax.annotate("Table " + r["paper_table"], (x, rate), textcoords="offset points", xytext=(6, 4), fontsize=8,
                    color=colour)
        points += 1


def line_plot(keys, rows, out_dir, title):
    key = keys[0]
    values, x_of, numeric = axis_values(rows, key)
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    # Keys with one value are constants of the sweep: they name no line.
    others = [k for k in keys[1:] if len(set(r[k] for r in rows)) > 1]
    groups = list(dict.fromkeys(tuple(r[k] for k in others) for r in rows))
    xs_all = sorted(x_of.values())
    # The planners' lines (and the paper's points) side by side, not on top.
    offsets = planner_offsets(len(planners), xs_all)
    panels = len(planners) if others else 1
    fig, axes = plt.subplots(1, panels, figsize=(7.5 if panels == 1 else 5.2 * panels, 4.8), sharey=True,
                             squeeze=False)
    for p_index, planner in enumerate(planners):
        ax = axes[0][p_index if others else 0]
        mine = [r for r in rows if r["planner"] == planner]
        if not others:
            # Each line thinner than the one before: a line drawn over an
            # equal one leaves its edges showing.
            draw_lines(ax, mine, key, x_of, COLOURS[p_index % len(COLOURS)], planner, offsets[p_index],
                       MARKERS[p_index % len(MARKERS)], 1.2 + 0.45 * (len(planners) - 1 - p_index))
            continue
        cmap = matplotlib.colormaps["viridis"]
        for g_index, group in enumerate(groups):
            colour = cmap(0.75 * g_index / max(1, len(groups) - 1))  # 0.75: no pale yellow on white
            label = ", ".join("%s=%s" % (k, v) for k, v in zip(others, group))
            draw_lines(ax, [r for r in mine if tuple(r[k] for k in others) == group], key, x_of, colour, label, 0)
        ax.set_title("planner " + planner, fontsize=10)
    constants = ", ".join("%s=%s" % (k, rows[0][k]) for k in keys[1:] if k not in others)
    for ax in axes[0]:
        if not numeric:
            ax.set_xticks(range(len(values)), values)
        elif all(float(v).is_integer() for v in values):
            ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
        ax.set_xlabel(key)
        ax.set_ylim(-0.02, 1.02)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    axes[0][0].set_ylabel("crash rate (95 % Wilson band)")
    fig.suptitle(title + (" (" + constants + ")" if constants else ""), fontsize=11)
    note = None
    if not others and len(planners) > 1:
        spread = offsets[-1] - offsets[0]
        note = ("planners drawn side by side, %s apart along %s, so that equal rates (e.g. two at 0) stay visible"
                % ("%.3g" % (spread / (len(planners) - 1)), key))
        fig.text(0.5, 0.01, note, ha="center", va="bottom", fontsize=7, color="#555555")
    fig.tight_layout(rect=(0, 0.03, 1, 1) if note else (0, 0, 1, 1))
    save(fig, out_dir, "crash-rate-" + safe(key))


def heatmaps(keys, rows, out_dir, title):
    kx, ky = keys[0], keys[1]
    rest = keys[2:]
    first_rest = tuple(rows[0][k] for k in rest)
    rows = [r for r in rows if tuple(r[k] for k in rest) == first_rest]
    xs, _, _ = axis_values(rows, kx)
    ys, _, _ = axis_values(rows, ky)
    for planner in dict.fromkeys(r["planner"] for r in rows):
        grid = [[float("nan")] * len(xs) for _ in ys]
        for r in rows:
            if r["planner"] == planner:
                grid[ys.index(r[ky])][xs.index(r[kx])] = float(r["crash_rate"])
        fig, ax = plt.subplots(figsize=(1.2 + 0.75 * len(xs), 1.4 + 0.55 * len(ys)))
        image = ax.imshow(grid, origin="lower", cmap="viridis", vmin=0, vmax=1, aspect="auto")
        for (j, i) in itertools.product(range(len(ys)), range(len(xs))):
            value = grid[j][i]
            ax.text(i, j, "%.2f" % value, ha="center", va="center", fontsize=7,
                    color="white" if value < 0.6 else "black")
        ax.set_xticks(range(len(xs)), xs)
        ax.set_yticks(range(len(ys)), ys)
        ax.set_xlabel(kx)
        ax.set_ylabel(ky)
        ax.set_title("%s: crash rate of %s" % (title, planner) +
                     "".join(", %s=%s" % (k, v) for k, v in zip(rest, first_rest)), fontsize=9)
        fig.colorbar(image, ax=ax, label="crash rate")
        fig.tight_layout()
        save(fig, out_dir, "heatmap-" + safe(planner))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep_csv")
    parser.add_argument("out_dir")
    parser.add_argument("--title", default="dynav sweep")
    args = parser.parse_args()
    keys, rows = read_rows(args.sweep_csv)
    if not keys or not rows:
        sys.exit("sweep_plots.py: %s has no varied key or no rows" % args.sweep_csv)
    os.makedirs(args.out_dir, exist_ok=True)
    line_plot(keys, rows, args.out_dir, args.title)
    if len(keys) >= 2:
        heatmaps(keys, rows, args.out_dir, args.title)


if __name__ == "__main__":
    main()
