// dynav.run: a batch of runs with a planner of the world (RunBatch on worker
// threads, without the GIL) or a Python callable, which Ctrl-C stops within
// a run, raising dynav.Interrupted with the rows finished.
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "bindings.h"
#include "dynav/batch.h"
#include "dynav/spl.h"
#include "py_simulation.h"

namespace dynav_python {

namespace {

// The command line's bounds (dynav run --runs, --jobs).
constexpr long long kMaxRuns = 1000000;
constexpr long long kMaxJobs = 256;

// Made once by BindRun and kept for the life of the process.
py::handle InterruptedType() {
  static PyObject* type =
      PyErr_NewException("dynav.Interrupted", PyExc_KeyboardInterrupt, nullptr);
  return type;
}

[[noreturn]] void RaiseInterrupted(py::list rows, int total) {
  const py::object error = InterruptedType()(
      "interrupted after " + std::to_string(py::len(rows)) + " of " + std::to_string(total) +
      " rows; the rows finished are in .rows");
  error.attr("rows") = rows;
  PyErr_SetObject(InterruptedType().ptr(), error.ptr());
  throw py::error_already_set();
}

py::list RunByName(const WorldPtr& world, py::handle name, int runs, int jobs) {
  dynav::BatchOptions options;
  options.runs = runs;
  options.jobs = jobs;
  options.planners = {PlannerNamed(*world, name).name};
  std::atomic<bool> stop{false};
  options.stop = &stop;
  dynav::BatchResult result;
  bool interrupted = false;
  {
    // The batch runs on its own thread while this one, holding the GIL every
    // 50 ms, lets Python see a Ctrl-C.
    auto batch = std::async(std::launch::async, [&] { return dynav::RunBatch(*world, options); });
    py::gil_scoped_release release;
    while (batch.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        stop = true;
        interrupted = true;
        PyErr_Clear();
      }
    }
    result = batch.get();
  }
  if (!result.failures.empty()) throw std::runtime_error(result.failures.front());
  py::list rows;
  for (const dynav::RunRecord& r : result.records) rows.append(RecordDict(r));
  if (interrupted) RaiseInterrupted(rows, runs);
  return rows;
}

// A callable's name for the records: its __name__, else its type's.
std::string CallableName(py::handle planner) {
  if (py::hasattr(planner, "__name__")) {
    const py::object name = planner.attr("__name__");
    if (py::isinstance<py::str>(name)) return name.cast<std::string>();
  }
  return Py_TYPE(planner.ptr())->tp_name;
}

py::list RunCallable(const WorldPtr& world, py::handle policy, int runs) {
  const std::string label = CallableName(policy);
  const double shortest = dynav::FreeShortestDistance(*world);  // SPL, as RunBatch sets it
  py::list rows;
  for (int run = 0; run < runs; ++run) {
    auto holder = std::make_shared<PySimulation>(world, world->planners.at(0), run, label);
    const py::object handle = py::cast(holder);
    try {
      while (!holder->sim.done()) {
        const py::object move = policy(handle);
        const std::string context = "planner '" + label + "' at run " + std::to_string(run) + ", tick " +
                                    std::to_string(holder->sim.tick());
        // Over the robot's limits is the run's outcome (invalid), not an error.
        holder->Step(MoveArg(move, holder->sim.robot().max_speed, context));
      }
    } catch (const py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt)) RaiseInterrupted(rows, runs);
      throw;
    }
    dynav::RunRecord r = holder->sim.record();
    r.spl = dynav::Spl(shortest, r);
    rows.append(RecordDict(r));
  }
  return rows;
}

}  // namespace

void BindRun(py::module_& m) {
  m.attr("Interrupted") = InterruptedType();
  m.attr("Interrupted").attr("__doc__") =
      "Ctrl-C stopped dynav.run; .rows holds the rows of the runs it finished.";

  m.def("run", [](py::object world, py::object planner, py::object runs, py::object jobs) {
    const WorldPtr w = WorldArg(world);
    const int n = runs.is_none() ? w->runs : static_cast<int>(IntArg(runs, "runs", 1, kMaxRuns));
    const int j = static_cast<int>(IntArg(jobs, "jobs", 1, kMaxJobs));
    if (py::isinstance<py::str>(planner)) return RunByName(w, planner, n, j);
    if (!PyCallable_Check(planner.ptr()))
      throw py::type_error("planner must be a planner name of the world or a callable (Simulation -> "
                           "(vx, vy)), got " + Describe(planner));
    return RunCallable(w, planner, n);
  }, py::arg("world"), py::arg("planner"), py::arg("runs") = py::none(), py::arg("jobs") = 1,
  "Runs 0..runs-1 (the world's runs by default) with a planner of the world (by name, on `jobs` "
  "threads) or a callable that takes the Simulation at the start of each tick and returns (vx, vy); "
  "a list of dicts with the runs.csv columns and 'message' (why a run ended invalid: a move outside the "
  "robot's max_speed ends it, unlike Simulation.step, which raises ValueError). Ctrl-C raises "
  "dynav.Interrupted with the rows finished.");
}

}  // namespace dynav_python
