"""Ctrl-C in dynav.run stops it within a second and keeps the rows it
finished (dynav.Interrupted, a KeyboardInterrupt)."""
import os
import signal
import subprocess
import sys
import time

import dynav

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TABLE1 = os.path.join(ROOT, "worlds", "paper", "table1-sparse.yaml")

# Python's own Ctrl-C handler in the child, whatever it inherits: a shell
# without job control starts background commands with SIGINT ignored, and a
# Python started so keeps ignoring it (a CI run launched with `cmd &` then
# saw every batch finish).
SCRIPT = """
import signal, sys, time, dynav
signal.signal(signal.SIGINT, signal.default_int_handler)
world = dynav.load_world(sys.argv[1])
print("ready", flush=True)
try:
    dynav.run(world, %s, runs=20000, jobs=2)
    print("finished")
except dynav.Interrupted as stopped:
    assert isinstance(stopped, KeyboardInterrupt)
    rows = stopped.rows
    assert [r["run"] for r in rows] == list(range(len(rows)))  # the runs finished, in order
    print("interrupted", len(rows), time.monotonic(), flush=True)
"""


def interrupt(planner):
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(dynav.__file__)))
    child = subprocess.Popen([sys.executable, "-c", SCRIPT % planner, TABLE1], stdout=subprocess.PIPE, text=True,
                             env=env)
    assert child.stdout.readline() == "ready\n"
    time.sleep(1.5)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=30)
    words = out.split()
    assert words[0] == "interrupted", out
    return int(words[1]), float(words[2]) - sent


def test_ctrl_c_stops_a_named_planners_batch_within_a_second_keeping_its_rows():
    rows, delay = interrupt('"A"')
    assert 0 < rows < 20000 and delay < 1.0


def test_ctrl_c_stops_a_python_planners_batch_keeping_its_rows():
    rows, delay = interrupt("lambda sim: (1, 1)")
    assert 0 < rows < 20000 and delay < 1.0
