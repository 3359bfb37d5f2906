// dynav.World (read-only, picklable) and the ways to make one: a path, YAML
// text, a dict.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cerrno>
#include <filesystem>

#include "bindings.h"
#include "dynav/plugin.h"
#include "dynav/world_loader.h"
#include "dynav/world_writer.h"

namespace dynav_python {

using dynav::WorldDef;

namespace {

constexpr const char* kTextSource = "<string>";

WorldPtr FromYaml(py::handle text, py::handle source) {
  const std::string yaml = StrArg(text, "text");
  const std::string name = StrArg(source, "source");
  return std::make_shared<WorldDef>(dynav::LoadWorldFromString(yaml, name));
}

// A path: str, bytes or os.PathLike; a missing file is FileNotFoundError.
// The file system's name of path (str or os.PathLike); FileNotFoundError
// naming what when nothing is there.
std::string ExistingPath(py::handle path, const std::string& what) {
  py::object fs;
  try {
    // os.fspath, then the file system's bytes (a str may hold surrogate escapes).
    fs = py::module_::import("os").attr("fsencode")(path);
  } catch (const py::error_already_set& e) {
    if (!e.matches(PyExc_TypeError)) throw;
    throw py::type_error("path must be a str or os.PathLike, got " + Describe(path));
  }
  const std::string text = py::reinterpret_borrow<py::bytes>(fs);
  std::error_code error;
  if (text.find('\0') != std::string::npos) throw py::value_error("path contains a NUL character");
  if (!std::filesystem::exists(text, error)) {
    PyErr_SetObject(PyExc_FileNotFoundError,
                    py::make_tuple(ENOENT, "no such " + what, py::module_::import("os").attr("fsdecode")(fs)).ptr());
    throw py::error_already_set();
  }
  return text;
}

WorldPtr FromPath(py::handle path) {
  return std::make_shared<WorldDef>(dynav::LoadWorld(ExistingPath(path, "world file")));
}

py::array_t<double> ObstacleList(const WorldDef& w) {
  const auto& list = w.obstacles.list;
  py::array_t<double> out({static_cast<py::ssize_t>(list.size()), py::ssize_t{6}});
  double* row = out.mutable_data();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const dynav::ObstacleSpec& o = list[i];
    for (double v : {o.position.x(), o.position.y(), o.velocity.x(), o.velocity.y(), o.radius,
                     static_cast<double>(i)})
      *row++ = v;
  }
  out.attr("flags").attr("writeable") = false;
  return out;
}

py::dict Arena(const WorldDef& w) {
  py::dict d;
  d["width"] = w.arena.width;
  d["height"] = w.arena.height;
  d["map_path"] = w.arena.map_path.empty() ? py::object(py::none()) : py::str(w.arena.map_path);
  if (w.arena.blocked.empty()) {
    d["blocked"] = py::none();
  } else {  // [y, x], as Simulation.grid
    py::array_t<std::uint8_t> cells({w.arena.height, w.arena.width});
    std::copy(w.arena.blocked.begin(), w.arena.blocked.end(), cells.mutable_data());
    cells.attr("flags").attr("writeable") = false;
    d["blocked"] = cells;
  }
  return d;
}

py::dict Robot(const WorldDef& w) {
  py::dict d;
  d["start"] = py::make_tuple(w.robot.start.x, w.robot.start.y);
  d["goal"] = py::make_tuple(w.robot.goal.x, w.robot.goal.y);
  d["max_speed"] = w.robot.max_speed;
  d["radius"] = w.robot.radius;
  d["goal_tolerance"] = w.robot.EffectiveGoalTolerance();
  const dynav::KinematicsDef& k = w.robot.kinematics;
  d["model"] = dynav::RobotModelName(k.model);
  if (k.continuous()) {  // the continuous limits, floats (max_speed above is the grid's integer)
    py::dict limits;
    limits["max_speed"] = k.max_speed;
    limits["max_accel"] = k.max_accel;
    if (k.model == dynav::RobotModel::kUnicycle) {
      limits["max_omega"] = k.max_omega;
      limits["max_alpha"] = k.max_alpha;
    }
    d["kinematics"] = limits;
  }
  return d;
}

py::dict Obstacles(const WorldDef& w) {
  py::dict d;
  d["count"] = w.obstacles.has_list ? static_cast<int>(w.obstacles.list.size()) : w.obstacles.count;
  d["radius"] = w.obstacles.radius;
  d["max_speed"] = w.obstacles.max_speed;
  d["speed"] = w.obstacles.speed == dynav::SpeedMode::kFixed ? "fixed" : "uniform";
  d["spawn_clearance"] = w.obstacles.spawn_clearance;
  // Rows x, y, vx, vy, radius, id; None for random placement.
  d["list"] = w.obstacles.has_list ? py::object(ObstacleList(w)) : py::object(py::none());
  return d;
}

py::dict Sensing(const WorldDef& w) {
  py::dict d;
  for (const dynav::PlannerDef& p : w.planners) {
    py::dict s;
    s["sensing_radius"] = p.sensing.sensing_radius;
    s["safety_margin"] = p.sensing.safety_margin;
    d[py::str(p.name)] = s;
  }
  return d;
}

}  // namespace

void BindWorld(py::module_& m) {
  py::class_<WorldDef, std::shared_ptr<WorldDef>>(m, "World",
      "A world file, read once and then read-only. Make one with load_world(path), "
      "World.from_yaml(text) or World.from_dict(d).")
      .def_static("from_yaml", [](py::object text, py::object source) { return FromYaml(text, source); },
                  py::arg("text"), py::arg("source") = kTextSource,
                  "A world from YAML text; source names it in messages and is the folder a relative "
                  "map path is read from.")
      .def_static("from_dict", [](py::object d) {
        if (!PyDict_Check(d.ptr())) throw py::type_error("from_dict needs a dict, got " + Describe(d));
        // JSON is YAML: the loader checks every key as it does a file's.
        const py::object text = py::module_::import("json").attr("dumps")(d, py::arg("allow_nan") = false);
        return FromYaml(text, py::str(kTextSource));
      }, py::arg("d"), "A world from a dict of the world file's keys (JSON types only).")
      .def_property_readonly("name", [](const WorldDef& w) { return w.name; })
      .def_property_readonly("seed", [](const WorldDef& w) { return w.seed; })
      .def_property_readonly("runs", [](const WorldDef& w) { return w.runs; })
      .def_property_readonly("max_ticks", [](const WorldDef& w) { return w.max_ticks; })
      .def_property_readonly("substeps", [](const WorldDef& w) { return w.physics.substeps; })
      .def_property_readonly("source", [](const WorldDef& w) { return w.source_path; })
      .def_property_readonly("planners", [](const WorldDef& w) {
        std::vector<std::string> names;
        for (const dynav::PlannerDef& p : w.planners) names.push_back(p.name);
        return names;
      })
      .def_property_readonly("arena", &Arena, "width, height, map_path and blocked ([y, x] uint8 or None)")
      .def_property_readonly("robot", &Robot, "start, goal, max_speed, radius, goal_tolerance, model and, for a continuous robot, kinematics (its limits)")
      .def_property_readonly("obstacles", &Obstacles,
                             "count, radius, max_speed, speed, spawn_clearance and list (rows x, y, vx, "
                             "vy, radius, id; None for random placement)")
      .def_property_readonly("sensing", &Sensing, "per planner: sensing_radius, safety_margin")
      .def("to_yaml", [](const WorldDef& w) { return dynav::FormatWorldYaml(w); },
           "The world file that reads back as this world (dynav's world.yaml).")
      .def("__repr__", [](const WorldDef& w) {
        return "<dynav.World '" + w.name + "': " + std::to_string(w.arena.width) + "x" +
               std::to_string(w.arena.height) + ", " + std::to_string(w.planners.size()) + " planners, " +
               std::to_string(w.runs) + " runs>";
      })
      // Pickled as its world file: what dynav writes as world.yaml reads back the same.
      .def(py::pickle(
          [](const WorldDef& w) { return py::make_tuple(dynav::FormatWorldYaml(w), w.source_path); },
          [](py::tuple state) {
            if (state.size() != 2) throw py::value_error("bad World pickle state");
            WorldDef w = dynav::LoadWorldFromString(StrArg(state[0], "state"), StrArg(state[1], "state"));
            return std::make_shared<WorldDef>(std::move(w));
          }));

  m.def("load_plugin", [](py::object path) { return dynav::LoadPlugin(ExistingPath(path, "plugin file")); },
        py::arg("path"),
        "Loads a planner plugin (a shared library built with DYNAV_PLUGIN, dynav/plugin.h) and returns "
        "the planner types it registered; worlds read after it may name them. A plugin loads once per "
        "path. A bad one raises dynav.InputError naming it.");
  m.def("load_world", [](py::object path) { return FromPath(path); }, py::arg("path"),
        "Reads a world file (str or os.PathLike). A missing file raises FileNotFoundError; bad "
        "input raises dynav.InputError (a ValueError) with the command line's FILE:LINE:COL message.");
}

}  // namespace dynav_python
