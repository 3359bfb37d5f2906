#include "py_simulation.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <climits>

#include "bindings.h"
#include "dynav/spl.h"

namespace dynav_python {

using dynav::Simulation;

namespace {

dynav::PlannerDef Labelled(dynav::PlannerDef def, const std::string& label) {
  if (!label.empty()) def.name = label;
  return def;
}

py::object ReadOnly(py::array array) {
  array.attr("flags").attr("writeable") = false;
  return std::move(array);
}

// Rows x, y, vx, vy, radius, id of the obstacles sensed this tick.
py::object ObstacleArray(const Simulation& sim) {
  const auto& sensed = sim.sensed();
  py::array_t<double> out({static_cast<py::ssize_t>(sensed.size()), py::ssize_t{6}});
  double* row = out.mutable_data();
  for (const dynav::SensedObstacle& o : sensed) {
    for (double v : {o.position.x(), o.position.y(), o.velocity.x(), o.velocity.y(), o.radius,
                     static_cast<double>(o.id)})
      *row++ = v;
  }
  return ReadOnly(std::move(out));
}

// [y, x] is the grid's own row-major index y * width + x.
py::object GridArray(const Simulation& sim) {
  const dynav::PlanningGrid& g = sim.grid();
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(g.height()), static_cast<py::ssize_t>(g.width())});
  std::uint8_t* cell = out.mutable_data();
  const dynav::CellState* state = g.data();
  const int n = g.size();
  for (int i = 0; i < n; ++i) cell[i] = state[i] != dynav::CellState::kFree;
  return ReadOnly(std::move(out));
}

// A move or a continuous command as Python sees it: (vx, vy) integers for
// the grid robot, (vx, vy) or (speed, omega) floats for a continuous one.
py::tuple CommandTuple(const dynav::MoveCommand& c, dynav::RobotModel model) {
  if (model == dynav::RobotModel::kGrid || !c.continuous) return py::make_tuple(c.vx, c.vy);
  if (model == dynav::RobotModel::kUnicycle) return py::make_tuple(c.speed, c.omega);
  return py::make_tuple(c.velocity_x, c.velocity_y);
}

std::shared_ptr<PySimulation> Replay(WorldPtr world, const std::string& planner, int run,
                                     const std::string& label, const py::list& moves) {
  auto s = std::make_shared<PySimulation>(world, PlannerNamed(*world, py::str(planner)), run, label);
  const dynav::RobotModel model = world->robot.kinematics.model;
  for (const py::handle move : moves) {
    if (s->sim.done()) throw py::value_error("Simulation state plays past the end of its run");
    // A move dynav.run played past max_speed replays as the invalid end it was.
    s->Step(model == dynav::RobotModel::kGrid ? MoveArg(move, s->sim.robot().max_speed, "Simulation state")
                                              : ContinuousCommandArg(move, model, "Simulation state"));
  }
  return s;
}

py::list ListArg(py::handle value, const std::string& name) {
  if (!PyList_Check(value.ptr())) throw py::type_error(name + " must be a list, got " + Describe(value));
  return py::reinterpret_borrow<py::list>(value);
}

py::tuple State(const PySimulation& s) {
  py::list moves;
  for (const dynav::MoveCommand& c : s.moves) moves.append(CommandTuple(c, s.world->robot.kinematics.model));
  return py::make_tuple(std::const_pointer_cast<dynav::WorldDef>(s.world), s.def.name, s.sim.record().run,
                        s.sim.planner().name, moves);
}

// A copy replays the moves as unpickling does (the world is shared: it is
// read-only).
std::shared_ptr<PySimulation> Copy(const PySimulation& s) {
  const py::tuple t = State(s);
  return Replay(s.world, s.def.name, s.sim.record().run, s.sim.planner().name, t[4].cast<py::list>());
}

py::list CellList(const std::vector<dynav::Cell>& cells) {
  py::list out;
  for (const dynav::Cell& c : cells) out.append(py::make_tuple(c.x, c.y));
  return out;
}

py::dict OverlayDict(const dynav::Overlay& overlay) {
  py::dict d;
  d["label"] = overlay.label;
  d["kind"] = dynav::OverlayKindName(overlay.kind);
  switch (overlay.kind) {
    case dynav::OverlayKind::kCells:
      d["cells"] = CellList(overlay.cells);
      break;
    case dynav::OverlayKind::kPaths: {
      py::list paths;
      for (const dynav::OverlayPath& path : overlay.paths) {
        py::list points;
        for (const dynav::Vec2& p : path.points) points.append(py::make_tuple(p.x(), p.y()));
        py::dict entry;
        entry["points"] = points;
        entry["end_radius"] = path.end_radius;
        paths.append(entry);
      }
      d["paths"] = paths;
      break;
    }
    case dynav::OverlayKind::kDisks: {
      py::list disks;
      for (const dynav::OverlayDisk& disk : overlay.disks)
        disks.append(py::make_tuple(disk.centre.x(), disk.centre.y(), disk.radius));
      d["disks"] = disks;
      break;
    }
  }
  return d;
}

// What the Simulation's planner would do now (Simulation.plan).
py::dict Plan(PySimulation& s) {
  if (s.sim.done()) throw py::value_error("Simulation.plan: the run has ended (" +
                                          std::string(dynav::OutcomeName(s.sim.record().outcome)) + ")");
  if (!s.planner) {
    s.planner = dynav::CreatePlanner(s.def);
    s.planner->StartRun(s.sim.run_context());
    s.cost = std::make_unique<dynav::CostLayer>(s.sim.grid().size());
  }
  const dynav::PlanOutput plan = s.planner->Plan(s.sim.grid(), s.sim.robot(), s.sim.sensed(), s.sim.goal(), s.cost.get());
  py::dict d;
  d["command"] = CommandTuple(plan.command, s.world->robot.kinematics.model);
  d["path"] = CellList(plan.path);
  py::list overlays;
  for (const dynav::Overlay& overlay : plan.diagnostics.overlays) overlays.append(OverlayDict(overlay));
  d["overlays"] = overlays;
  py::dict counters;
  for (const dynav::CounterIncrement& c : plan.diagnostics.counters) {
    const py::str name(c.name);
    counters[name] = (counters.contains(name) ? counters[name].cast<long long>() : 0) + c.by;
  }
  d["counters"] = counters;
  return d;
}

}  // namespace

PySimulation::PySimulation(WorldPtr w, const dynav::PlannerDef& d, int run, const std::string& label)
    : world(std::move(w)), def(d), sim(*world, Labelled(d, label), run) {}

const char* PySimulation::Step(dynav::MoveCommand command) {
  if (sim.done()) throw py::value_error("Simulation.step: the run has ended (" +
                                        std::string(dynav::OutcomeName(sim.record().outcome)) + ")");
  moves.push_back(command);
  sim.Step(command);
  return sim.done() ? dynav::OutcomeName(sim.record().outcome) : "running";
}

void BindSimulation(py::module_& m) {
  py::class_<PySimulation, std::shared_ptr<PySimulation>>(m, "Simulation")
      .def(py::init([](py::object world, py::object run, py::object planner) {
             const WorldPtr w = WorldArg(world);
             const int index = static_cast<int>(IntArg(run, "run", 0, INT_MAX));
             return std::make_shared<PySimulation>(w, PlannerNamed(*w, planner), index, "");
           }),
           py::arg("world"), py::arg("run") = 0, py::arg("planner") = "",
           "Run `run` of world, in the state run `run` of `dynav run` starts from; planner "
           "names whose sensing it uses (the world's first by default).")
      .def_property_readonly("world", [](const PySimulation& s) { return std::const_pointer_cast<dynav::WorldDef>(s.world); })
      .def_property_readonly("run", [](const PySimulation& s) { return s.sim.record().run; })
      .def_property_readonly("planner", [](const PySimulation& s) { return s.sim.planner().name; })
      .def_property_readonly("tick", [](const PySimulation& s) { return s.sim.tick(); })
      .def_property_readonly("robot_cell", [](const PySimulation& s) {
        return std::make_pair(s.sim.robot().cell.x, s.sim.robot().cell.y);
      })
      .def_property_readonly("pose", [](const PySimulation& s) {
        const dynav::RobotState& r = s.sim.robot();
        const dynav::Vec2 centre = dynav::RobotCentre(r);
        const double heading = r.kinematics.model == dynav::RobotModel::kUnicycle ? r.heading : 0.0;
        return py::make_tuple(centre.x(), centre.y(), heading);
      }, "(x, y, heading): the robot's centre and, for a unicycle, its heading (radians from +x; 0 for the "
         "other models); the grid robot's centre is its cell's")
      .def_property_readonly("velocity", [](const PySimulation& s) {
        const dynav::Vec2 v = s.sim.robot().velocity;
        return py::make_tuple(v.x(), v.y());
      }, "(vx, vy): a continuous robot's velocity, units per tick (a holonomic robot's last command, a "
         "unicycle's at the tick's start); (0, 0) for the grid robot")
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
      }, "float64 (N, 6): x, y, vx, vy, radius, id of the obstacles sensed this tick (read-only)")
      .def_property_readonly("scan", [](const PySimulation& s) -> py::object {
        const std::vector<double>& ranges = s.sim.scan();
        py::array_t<double> out(static_cast<py::ssize_t>(ranges.size()));
        std::copy(ranges.begin(), ranges.end(), out.mutable_data());
        return ReadOnly(std::move(out));
      }, "float64 (beams,): a lidar's ranges as the planner gets them this tick, counter-clockwise from beam 0 "
         "(empty for other sensors, and before a delayed reading arrives; read-only)")
      .def_property_readonly("grid", [](PySimulation& s) {
        if (s.grid_tick != s.sim.tick()) {
          s.grid = GridArray(s.sim);
          s.grid_tick = s.sim.tick();
        }
        return s.grid;
      }, "uint8 (height, width), [y, x]: 1 where the planners see a blocked cell (read-only)")
      .def("step", [](PySimulation& s, py::object velocity) {
        const dynav::RobotModel model = s.world->robot.kinematics.model;
        if (model == dynav::RobotModel::kGrid)
          return s.Step(CommandArg(velocity, s.sim.robot().max_speed, "Simulation.step"));
        const dynav::MoveCommand command = ContinuousCommandArg(velocity, model, "Simulation.step");
        if (const std::string problem = s.sim.CommandProblem(command); !problem.empty())
          throw py::value_error("Simulation.step: " + problem + " (nothing played)");
        return s.Step(command);
      }, py::arg("velocity"), "Plays one tick with the robot model's command: a move (vx, vy) of integers for the grid "
      "robot, a velocity (vx, vy) for a holonomic one, a twist (speed, omega) for a unicycle, per tick. Returns "
      "'running', 'reached', 'crashed' or 'timeout'. A command outside the robot's limits (max_speed; a continuous "
      "robot's max_accel, max_omega, max_alpha) raises ValueError and plays nothing (dynav.run ends such a run "
      "'invalid' instead).")
      .def("plan", &Plan,
           "What the Simulation's planner (the world's planner named at construction) would command now, "
           "without playing it: a dict with 'command' (vx, vy), 'path' (the cells it means to cross, robot "
           "cell first), 'overlays' (each a dict with 'label', 'kind' and its shapes: 'cells' [(x, y)], "
           "'paths' [{'points': [(x, y)], 'end_radius'}] or 'disks' [(x, y, radius)]: what frames draw) and "
           "'counters' (this tick's increments of the planner's counters). The planner is made at the first "
           "call and keeps its state between calls, as in a run; step(plan()['command']) plays the "
           "planner's own run. ValueError once the run has ended.")
      .def_property_readonly("done", [](const PySimulation& s) { return s.sim.done(); })
      .def_property_readonly("record", [](PySimulation& s) -> py::object {
        if (!s.sim.done()) return py::none();
        dynav::RunRecord r = s.sim.record();
        if (s.shortest < 0.0) s.shortest = dynav::FreeShortestDistance(s.sim.world());
        r.spl = dynav::Spl(s.shortest, r);  // as RunBatch sets it
        return RecordDict(r);
      })
      // Pickled and copied as (world, planner, run, label, moves): the run is
      // deterministic, so replaying the moves gives the same state.
      .def(py::pickle(&State, [](py::tuple t) {
        if (t.size() != 5) throw py::value_error("bad Simulation pickle state");
        const WorldPtr w = WorldArg(t[0]);
        return Replay(w, StrArg(t[1], "planner"), static_cast<int>(IntArg(t[2], "run", 0, INT_MAX)),
                      StrArg(t[3], "label"), ListArg(t[4], "moves"));
      }))
      .def("__copy__", &Copy)
      .def("__deepcopy__", [](const PySimulation& s, py::object) { return Copy(s); }, py::arg("memo"));
}

}  // namespace dynav_python
