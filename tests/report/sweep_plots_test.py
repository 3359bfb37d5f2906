"""scripts/sweep_plots.py: the crash-rate plot keeps equal lines apart.

Two planners at the same rate (C and O both at 0 crashes) used to be drawn on
top of each other, so the later one hid the first. Run by ctest with Debian's
python3 and python3-matplotlib: python3 tests/report/sweep_plots_test.py
"""
import importlib.util
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "sweep_plots.py")
spec = importlib.util.spec_from_file_location("sweep_plots", SCRIPT)
sweep_plots = importlib.util.module_from_spec(spec)
spec.loader.exec_module(sweep_plots)


def row(count, planner, rate):
    return {"obstacles.count": str(count), "planner": planner, "crash_rate": str(rate), "crash_lo": "0",
            "crash_hi": str(min(1.0, rate + 0.1)), "paper_crash_rate": "", "paper_table": ""}


class CrashRatePlot(unittest.TestCase):
    def setUp(self):
        self.figures = []
        self.saved = sweep_plots.save
        sweep_plots.save = lambda fig, out_dir, name: self.figures.append((fig, name))

    def tearDown(self):
        sweep_plots.save = self.saved

    def test_offsets_are_distinct_and_centred(self):
        offsets = sweep_plots.planner_offsets(4, [1.0, 20.0])
        self.assertEqual(len(set(offsets)), 4)
        self.assertAlmostEqual(sum(offsets), 0.0)
        self.assertEqual(sweep_plots.planner_offsets(1, [1.0, 20.0]), [0.0])

    def test_equal_lines_stay_apart(self):
        rows = []
        for count in (1, 5, 10, 20):
            rows += [row(count, "A", 0.2), row(count, "B", 0.1), row(count, "C", 0.0), row(count, "O", 0.0)]
        sweep_plots.line_plot(["obstacles.count"], rows, "/nonexistent", "test")
        fig, name = self.figures[0]
        self.assertEqual(name, "crash-rate-obstacles.count")
        lines = {line.get_label(): line for line in fig.axes[0].get_lines() if line.get_label() in "ABCO"}
        c, o = lines["C"], lines["O"]
        self.assertEqual(list(c.get_ydata()), list(o.get_ydata()))  # both at 0 everywhere
        for xc, xo in zip(c.get_xdata(), o.get_xdata()):
            self.assertGreater(xo - xc, 0.1)  # drawn side by side, not on top
        self.assertNotEqual(c.get_marker(), o.get_marker())
        self.assertGreater(c.get_linewidth(), o.get_linewidth())  # C's edges show around O's line
        self.assertTrue(any("side by side" in t.get_text() for t in fig.texts))


if __name__ == "__main__":
    sys.exit(unittest.main(verbosity=2))
