// dynav.Simulation: one run stepped from Python, with its arrays built once
// a tick and its moves kept so that pickling and copying replay them.
#pragma once

#include <pybind11/pybind11.h>

#include <vector>

#include "args.h"
#include "dynav/simulation.h"

namespace dynav_python {

struct PySimulation {
  // label names the run in its record (def.name when empty).
  PySimulation(WorldPtr world, const dynav::PlannerDef& def, int run, const std::string& label);
  const char* Step(dynav::MoveCommand command);  // "running" or the outcome

  WorldPtr world;
  dynav::PlannerDef def;  // the world's planner whose sensing the run uses
  dynav::Simulation sim;
  std::vector<dynav::MoveCommand> moves;  // played so far, for pickle and copy
  // .obstacles and .grid, built on the first read of a tick as new
  // read-only arrays: one taken earlier keeps its tick's values.
  py::object obstacles;
  py::object grid;
  int obstacles_tick = -1;
  int grid_tick = -1;
  // The world's obstacle-free shortest distance, for the record's SPL:
  // found on the first read of .record, not on every one.
  double shortest = -1.0;
};

}  // namespace dynav_python
