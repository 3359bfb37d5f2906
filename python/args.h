// Checking the arguments Python gives: every entry point converts with these
// so that a wrong value is a TypeError or ValueError saying what was given
// and what is expected, never pybind11's generic cast error or a crash.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "dynav/robot_state.h"
#include "dynav/world_def.h"

namespace dynav_python {

namespace py = pybind11;
using WorldPtr = std::shared_ptr<const dynav::WorldDef>;

// "None (NoneType)", "'11' (str)": a value for a message, cut to 60 characters.
std::string Describe(py::handle value);
// An integer in [lo, hi] (Python int or numpy integer; not bool, not float).
long long IntArg(py::handle value, const std::string& name, long long lo, long long hi);
// A finite float (int and numpy numbers too; not bool).
double FloatArg(py::handle value, const std::string& name);
std::string StrArg(py::handle value, const std::string& name);
// A dynav.World.
WorldPtr WorldArg(py::handle value, const std::string& name = "world");
// A move (vx, vy): a sequence of two integers (int, numpy integer or an
// integral float) each within [-max_speed, max_speed]. context starts the
// message, e.g. "Simulation.step" or "planner 'greedy' at run 3, tick 12".
dynav::MoveCommand CommandArg(py::handle value, int max_speed, const std::string& context);
// The same, but a component outside [-max_speed, max_speed] (within an int)
// is taken as given: the simulator then ends the run invalid (a planner's
// over-limit command is a recorded outcome, not an exception).
dynav::MoveCommand MoveArg(py::handle value, int max_speed, const std::string& context);
// A continuous robot's command, a sequence of two finite numbers: a
// holonomic robot's velocity (vx, vy), a unicycle's twist (speed, omega),
// both per tick (docs/MODEL.md, "Continuous robots"). Limits are the
// Simulation's to check (Simulation::CommandProblem).
dynav::MoveCommand ContinuousCommandArg(py::handle value, dynav::RobotModel model, const std::string& context);

}  // namespace dynav_python
