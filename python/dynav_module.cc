// The Python module `dynav` (docs/EMBEDDING.md): load_world, Simulation,
// run and Env (python/env.py), over the C++ Simulation API.
#include <pybind11/eval.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "dynav/batch.h"
#include "dynav/input_error.h"
#include "dynav/report_files.h"
#include "dynav/simulation.h"
#include "dynav/spl.h"
#include "dynav/world_loader.h"
#include "env_py.h"

namespace py = pybind11;
using namespace dynav;

namespace {

using WorldPtr = std::shared_ptr<const WorldDef>;

// The runs.csv columns, typed.
py::dict RecordDict(const RunRecord& r) {
  py::dict d;
  d["world"] = r.world;
  d["planner"] = r.planner;
  d["run"] = r.run;
  d["seed"] = r.seed;
  d["outcome"] = OutcomeName(r.outcome);
  d["crashed"] = r.crashed;
  d["iterations"] = r.iterations;
  d["moves"] = r.moves;
  d["ticks"] = r.ticks;
  d["distance"] = r.distance;
  d["min_clearance"] = r.min_clearance;
  d["crash_time"] = r.crash_time;
  d["repulsion_ticks"] = r.repulsion_ticks;
  // As in runs.csv: None (no crash), "static", or the obstacle's id.
  if (r.hit == RunRecord::kHitNone)
    d["hit"] = py::none();
  else if (r.hit == RunRecord::kHitStatic)
    d["hit"] = "static";
  else
    d["hit"] = r.hit;
  d["spl"] = r.spl;
  d["ticks_to_goal"] = r.outcome == Outcome::kReached ? r.ticks : -1;
  return d;
}

// The world's planner of that name (its first for ""); InputError otherwise.
const PlannerDef& PlannerNamed(const WorldDef& world, const std::string& name) {
  if (name.empty()) return world.planners.at(0);
  SelectPlanners(world, {name});  // throws for an unknown name
  return *std::find_if(world.planners.begin(), world.planners.end(),
                       [&](const PlannerDef& p) { return p.name == name; });
}

// A Simulation that keeps its world alive, and the arrays of this tick.
struct PySimulation {
  PySimulation(WorldPtr w, int run, const std::string& planner)
      : world(std::move(w)), sim(*world, PlannerNamed(*world, planner), run) {}
  WorldPtr world;
  Simulation sim;
  // .obstacles and .grid are built once a tick, on the first read, as new
  // read-only arrays: an array taken earlier keeps its tick's values, and
  // reading .grid twice in a tick costs one build (docs/PERFORMANCE.md).
  py::object obstacles;
  py::object grid;
  int obstacles_tick = -1;
  int grid_tick = -1;
};

py::object ReadOnly(py::array array) {
  array.attr("flags").attr("writeable") = false;
  return std::move(array);
}

py::object ObstacleArray(const Simulation& sim) {
  const auto& sensed = sim.sensed();
  py::array_t<double> out({static_cast<py::ssize_t>(sensed.size()), py::ssize_t{5}});
  double* row = out.mutable_data();
  for (const SensedObstacle& o : sensed) {
    *row++ = o.position.x();
    *row++ = o.position.y();
    *row++ = o.velocity.x();
    *row++ = o.velocity.y();
    *row++ = o.radius;
  }
  return ReadOnly(std::move(out));
}

// [y, x] is the grid's own row-major index y * width + x.
py::object GridArray(const Simulation& sim) {
  const PlanningGrid& g = sim.grid();
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(g.height()), static_cast<py::ssize_t>(g.width())});
  std::uint8_t* cell = out.mutable_data();
  const CellState* state = g.data();
  const int n = g.size();
  for (int i = 0; i < n; ++i) cell[i] = state[i] != CellState::kFree;
  return ReadOnly(std::move(out));
}

const char* Status(const Simulation& sim) {
  return sim.done() ? OutcomeName(sim.record().outcome) : "running";
}

MoveCommand ToCommand(const py::handle& v) {
  const auto pair = v.cast<std::pair<int, int>>();
  return MoveCommand{pair.first, pair.second};
}

// One run stepped with a Python policy, which sees the Simulation at the
// start of each tick.
RunRecord RunPolicy(const WorldPtr& world, const PlannerDef& def, int run, const py::function& policy) {
  auto holder = std::make_shared<PySimulation>(world, run, def.name);
  py::object handle = py::cast(holder);
  while (!holder->sim.done()) holder->sim.Step(ToCommand(policy(handle)));
  return holder->sim.record();
}

}  // namespace

PYBIND11_MODULE(dynav, m) {
  m.doc() = "dynav: a robot among moving obstacles (docs/EMBEDDING.md)";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });

  py::class_<WorldDef, std::shared_ptr<WorldDef>>(m, "World")
      .def_property_readonly("name", [](const WorldDef& w) { return w.name; })
      .def_property_readonly("runs", [](const WorldDef& w) { return w.runs; })
      .def_property_readonly("planners", [](const WorldDef& w) {
        std::vector<std::string> names;
        for (const PlannerDef& p : w.planners) names.push_back(p.name);
        return names;
      });
  m.def("load_world", [](const std::string& path) { return std::make_shared<WorldDef>(LoadWorld(path)); },
        py::arg("path"), "Reads a world file; raises dynav.InputError (a ValueError) on bad input.");

  py::class_<PySimulation, std::shared_ptr<PySimulation>>(m, "Simulation")
      .def(py::init([](std::shared_ptr<WorldDef> world, int run, const std::string& planner) {
             return std::make_shared<PySimulation>(world, run, planner);
           }),
           py::arg("world"), py::arg("run") = 0, py::arg("planner") = "",
           "Run `run` of world, in the state run `run` of `dynav run` starts from; planner "
           "names whose sensing it uses (the world's first by default).")
      .def_property_readonly("tick", [](const PySimulation& s) { return s.sim.tick(); })
      .def_property_readonly("robot_cell", [](const PySimulation& s) {
        return std::make_pair(s.sim.robot().cell.x, s.sim.robot().cell.y);
      })
      .def_property_readonly("goal", [](const PySimulation& s) {
        return std::make_pair(s.sim.goal().x, s.sim.goal().y);
      })
      .def_property_readonly("max_speed", [](const PySimulation& s) { return s.sim.robot().max_speed; })
      .def_property_readonly("obstacles", [](PySimulation& s) {
        if (s.obstacles_tick != s.sim.tick()) {
          s.obstacles = ObstacleArray(s.sim);
          s.obstacles_tick = s.sim.tick();
        }
        return s.obstacles;
      })
      .def_property_readonly("grid", [](PySimulation& s) {
        if (s.grid_tick != s.sim.tick()) {
          s.grid = GridArray(s.sim);
          s.grid_tick = s.sim.tick();
        }
        return s.grid;
      })
      .def("step", [](PySimulation& s, const py::object& v) {
        const MoveCommand c = ToCommand(v);
        const int vmax = s.sim.robot().max_speed;
        if (s.sim.done()) throw py::value_error("the run has ended");
        if (std::abs(c.vx) > vmax || std::abs(c.vy) > vmax)
          throw py::value_error("each velocity component must lie in [-max_speed, max_speed]");
        s.sim.Step(c);
        return Status(s.sim);
      }, py::arg("velocity"), "Plays one tick; returns 'running', 'reached', 'crashed' or 'timeout'.")
      .def_property_readonly("done", [](const PySimulation& s) { return s.sim.done(); })
      .def_property_readonly("record", [](const PySimulation& s) -> py::object {
        if (!s.sim.done()) return py::none();
        RunRecord r = s.sim.record();
        r.spl = Spl(FreeShortestDistance(s.sim.world()), r);  // as RunBatch sets it
        return RecordDict(r);
      });

  m.def("run", [](std::shared_ptr<WorldDef> world, const py::object& planner, int runs, int jobs) {
    py::list rows;
    if (py::isinstance<py::str>(planner)) {
      BatchOptions options;
      options.runs = runs;
      options.jobs = jobs;
      options.planners = {planner.cast<std::string>()};
      BatchResult result;
      {
        py::gil_scoped_release release;
        result = RunBatch(*world, options);
      }
      for (const RunRecord& r : result.records) rows.append(RecordDict(r));
      return rows;
    }
    const py::function policy = planner.cast<py::function>();
    PlannerDef def = world->planners.at(0);
    const double shortest = FreeShortestDistance(*world);  // SPL, as RunBatch sets it
    for (int run = 0; run < runs; ++run) {
      RunRecord r = RunPolicy(world, def, run, policy);
      r.spl = Spl(shortest, r);
      rows.append(RecordDict(r));
    }
    return rows;
  }, py::arg("world"), py::arg("planner"), py::arg("runs") = 20, py::arg("jobs") = 1,
  "Runs 0..runs-1 with a planner of the world (by name) or a callable that takes the Simulation "
  "at the start of each tick and returns (vx, vy); a list of dicts with the runs.csv columns.");

  py::exec(kEnvPy, m.attr("__dict__"));  // dynav.Env
}
