// dynav.Simulation: one run stepped from Python, with its arrays built once
// a tick and its moves kept so that pickling and copying replay them.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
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
  // def's planner for .plan(), made (and started on the run) at its first
  // call; a copy or an unpickled Simulation makes its own afresh.
  std::unique_ptr<dynav::Planner> planner;
  std::unique_ptr<dynav::CostLayer> cost;
};

}  // namespace dynav_python
