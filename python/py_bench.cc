// dynav._core.bench_ticks: the C++ side of bench/vector_env.py. It plays a
// list of moves through Simulation::Step alone, starting the next run
// whenever one ends, as Env.step does from Python, and returns the process
// CPU time per tick: the reference an Env.step is compared with.
#include <pybind11/stl.h>

#include <ctime>
#include <memory>

#include "bindings.h"
#include "dynav/simulation.h"

namespace dynav_python {

namespace {

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

}  // namespace

void BindBench(py::module_& m) {
  m.def("bench_ticks", [](py::object world, const std::vector<std::pair<int, int>>& moves) {
    const WorldPtr w = WorldArg(world);
    const dynav::PlannerDef& def = w->planners.at(0);
    for (const auto& [vx, vy] : moves) CommandArg(py::make_tuple(vx, vy), w->robot.max_speed, "bench_ticks");
    py::gil_scoped_release release;
    const double start = CpuSeconds();
    int run = 0;
    auto sim = std::make_unique<dynav::Simulation>(*w, def, run);
    for (const auto& [vx, vy] : moves)
      if (sim->Step({vx, vy})) sim = std::make_unique<dynav::Simulation>(*w, def, ++run);
    return (CpuSeconds() - start) / static_cast<double>(moves.empty() ? 1 : moves.size());
  }, py::arg("world"), py::arg("moves"), "CPU seconds per tick of moves played in C++ (bench/vector_env.py).");
}

}  // namespace dynav_python
