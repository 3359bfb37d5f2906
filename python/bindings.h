// What the binding files of the module dynav._core share (python/module.cc
// calls the Bind functions in order).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "args.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav_python {

void BindWorld(py::module_& m);       // py_world.cc: World, load_world
void BindSimulation(py::module_& m);  // py_simulation.cc: Simulation
void BindRun(py::module_& m);         // py_run.cc: run
void BindVectorSim(py::module_& m);   // py_vector_sim.cc: VectorSim
void BindBench(py::module_& m);       // py_bench.cc: bench_ticks
void BindRender(py::module_& m);      // py_render.cc: Renderer (when built with the renderer)

// The runs.csv columns of a record, typed (hit: None, "static" or an id).
py::dict RecordDict(const dynav::RunRecord& record);
// The world's planner of that name (its first for ""); ValueError otherwise.
const dynav::PlannerDef& PlannerNamed(const dynav::WorldDef& world, py::handle name);

}  // namespace dynav_python
