// dynav._core.VectorSim: VectorSim for Python. Every call makes new output
// arrays (a returned observation never changes later) and fills them with
// the GIL released. dynav.Env and dynav.VectorEnv (python/dynav/) wrap it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <thread>

#include "bindings.h"
#include "vector_sim.h"

namespace dynav_python {

namespace {

constexpr long long kMaxEnvs = 4096;  // about 100 MB of Table I runs
constexpr long long kMaxThreads = 256;

// Output arrays: leading dimension num_envs, or none when single.
struct Outputs {
  Outputs(const VectorSim& v, bool single) : n(v.num_envs()), single(single) {
    robot = Make<std::int64_t>({2});
    goal = Make<std::int64_t>({2});
    obstacles = Make<double>({v.max_obstacles(), VectorSim::kObstacleColumns});
    grid = Make<std::uint8_t>({v.height(), v.width()});
    has_scan = v.scan_beams() > 0;
    if (has_scan) scan = Make<double>({v.scan_beams()});
    continuous = v.continuous();
    if (continuous) {
      pose = Make<double>({3});
      command = Make<double>({2});
    }
  }
  template <typename T>
  py::array_t<T> Make(std::vector<py::ssize_t> shape) const {
    if (!single) shape.insert(shape.begin(), n);
    return py::array_t<T>(shape);
  }
  ObservationBuffers Buffers() {
    return {robot.mutable_data(),
            goal.mutable_data(),
            obstacles.mutable_data(),
            grid.mutable_data(),
            has_scan ? scan.mutable_data() : nullptr,
            continuous ? pose.mutable_data() : nullptr,
            continuous ? command.mutable_data() : nullptr};
  }
  py::dict Dict() const {
    py::dict d;
    d["robot"] = robot;
    d["goal"] = goal;
    d["obstacles"] = obstacles;
    d["grid"] = grid;
    if (has_scan) d["scan"] = scan;
    if (continuous) {
      d["pose"] = pose;
      d["command"] = command;
    }
    return d;
  }
  py::ssize_t n;
  bool single;
  py::array_t<std::int64_t> robot, goal;
  py::array_t<double> obstacles;
  py::array_t<std::uint8_t> grid;
  bool has_scan = false;
  py::array_t<double> scan;  // a lidar's ranges; only when has_scan
  bool continuous = false;
  py::array_t<double> pose, command;  // only for a continuous robot
};

// The largest |component| of a continuous robot's action: (max_speed,
// max_speed) for a holonomic velocity, (max_speed, max_omega) for a
// unicycle's twist (dynav/observation.py's action space).
std::pair<double, double> CommandHigh(const VectorSim& v) {
  const dynav::KinematicsDef& k = v.kinematics();
  return {k.max_speed, k.model == dynav::RobotModel::kUnicycle ? k.max_omega : k.max_speed};
}

// Throws unless a continuous robot's command lies within the action space's
// box: finite and at most its bound (with room for a float32 sample of it).
// What lies inside is played as the reachable command
// (Simulation::ReachableCommand).
void CheckInActionSpace(const VectorSim& v, const dynav::MoveCommand& command, const std::string& where) {
  const auto [high0, high1] = CommandHigh(v);
  const bool unicycle = v.kinematics().model == dynav::RobotModel::kUnicycle;
  const auto check = [&](double value, double high, const char* name) {
    if (!std::isfinite(value) || std::abs(value) > high * (1 + 1e-6))
      throw py::value_error(where + " holds " + name + " " + py::str(py::float_(value)).cast<std::string>() +
                            ", outside the action space [-" + py::str(py::float_(high)).cast<std::string>() + ", " +
                            py::str(py::float_(high)).cast<std::string>() + "]");
  };
  check(unicycle ? command.speed : command.velocity_x, high0, unicycle ? "speed" : "vx");
  check(unicycle ? command.omega : command.velocity_y, high1, unicycle ? "omega" : "vy");
}

// The batch of actions, (N, 2), checked against the action space: for the
// grid robot integers (or integral floats) within max_speed, for a
// continuous robot numbers within CommandHigh.
std::vector<dynav::MoveCommand> ActionsArg(py::handle value, const VectorSim& v) {
  const int n = v.num_envs(), max_speed = v.max_speed();
  py::array array = py::array::ensure(value);
  if (!array) {
    PyErr_Clear();
    throw py::type_error("actions must be an array of shape (" + std::to_string(n) + ", 2), got " +
                         Describe(value));
  }
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'f')
    throw py::type_error("actions must hold " + std::string(v.continuous() ? "numbers" : "integers") + ", got dtype " +
                         py::str(array.dtype()).cast<std::string>());
  if (array.ndim() != 2 || array.shape(0) != n || array.shape(1) != 2)
    throw py::value_error("actions must have shape (" + std::to_string(n) + ", 2), got " +
                          py::str(array.attr("shape")).cast<std::string>());
  std::vector<dynav::MoveCommand> commands(static_cast<size_t>(n));
  if (v.continuous()) {
    const auto floats = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
    const double* f = floats.data();
    const bool unicycle = v.kinematics().model == dynav::RobotModel::kUnicycle;
    for (int i = 0; i < n; ++i) {
      const double first = f[2 * i], second = f[2 * i + 1];
      commands[i] = unicycle ? dynav::MoveCommand::Twist(first, second)
                             : dynav::MoveCommand::Velocity(dynav::Vec2(first, second));
      CheckInActionSpace(v, commands[i], "actions[" + std::to_string(i) + "]");
    }
    return commands;
  }
  if (kind == 'f') {
    const auto floats = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
    const double* f = floats.data();
    for (py::ssize_t k = 0; k < 2 * n; ++k)
      if (!std::isfinite(f[k]) || f[k] != std::floor(f[k]))
        throw py::value_error("actions[" + std::to_string(k / 2) + "] holds " + std::to_string(f[k]) +
                              ", not an integer");
  }
  // Clip before the cast so that a huge float or uint64 cannot wrap into range.
  if (kind == 'u' || kind == 'f') {
    const py::object np = py::module_::import("numpy");
    array = np.attr("clip")(array, -max_speed - 1, max_speed + 1);
  }
  const auto ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
  const std::int64_t* a = ints.data();
  for (py::ssize_t k = 0; k < 2 * n; ++k)
    if (a[k] < -max_speed || a[k] > max_speed)
      throw py::value_error("actions[" + std::to_string(k / 2) + "] lies outside [-" + std::to_string(max_speed) +
                            ", " + std::to_string(max_speed) + "] (the robot's max_speed)");
  for (int i = 0; i < n; ++i) {
    commands[i].vx = static_cast<int>(a[2 * i]);
    commands[i].vy = static_cast<int>(a[2 * i + 1]);
  }
  return commands;
}

int DefaultThreads(int num_envs) {
  // One thread per 16 envs, up to the cores: below that, waking a thread
  // costs more than the ticks it would take.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(num_envs / 16, 1, cores);
}

py::tuple Step(VectorSim& v, const dynav::MoveCommand* commands, bool single) {
  if (!v.started()) throw py::value_error("call reset() before step()");
  Outputs out(v, single);
  const py::ssize_t n = v.num_envs();
  py::array_t<double> reward(n);
  py::array_t<bool> terminated(n), truncated(n);
  py::array_t<std::int64_t> run(n);
  py::array_t<std::uint8_t> status(n);
  const StepBuffers buffers{out.Buffers(),        reward.mutable_data(), terminated.mutable_data(),
                            truncated.mutable_data(), run.mutable_data(), status.mutable_data()};
  {
    py::gil_scoped_release release;
    v.Step(commands, buffers);
  }
  return py::make_tuple(out.Dict(), reward, terminated, truncated, run, status);
}

}  // namespace

void BindVectorSim(py::module_& m) {
  py::class_<VectorSim>(m, "VectorSim", "N runs stepped together in C++ (python/vector_sim.h).")
      .def(py::init([](py::object world, py::object num_envs, py::object planner, py::object threads,
                       py::object reached, py::object crashed, py::object tick, py::object progress,
                       py::object frames) {
             const WorldPtr w = WorldArg(world);
             const int n = static_cast<int>(IntArg(num_envs, "num_envs", 1, kMaxEnvs));
             const int t = threads.is_none() ? DefaultThreads(n)
                                             : static_cast<int>(IntArg(threads, "threads", 1, kMaxThreads));
             const RewardDef reward{FloatArg(reached, "reward reached"), FloatArg(crashed, "reward crashed"),
                                    FloatArg(tick, "reward tick"), FloatArg(progress, "reward progress")};
             if (!PyBool_Check(frames.ptr())) throw py::type_error("frames must be a bool, got " + Describe(frames));
             return std::make_unique<VectorSim>(w, PlannerNamed(*w, planner), n, t, reward, frames.ptr() == Py_True);
           }),
           py::arg("world"), py::arg("num_envs"), py::arg("planner") = "", py::arg("threads") = py::none(),
           py::arg("reached") = 1.0, py::arg("crashed") = -1.0, py::arg("tick") = -0.001,
           py::arg("progress") = 0.0, py::arg("frames") = false)
      .def_property_readonly("num_envs", &VectorSim::num_envs)
      .def_property_readonly("threads", &VectorSim::threads)
      .def_property_readonly("max_obstacles", &VectorSim::max_obstacles)
      .def_property_readonly("scan_beams", &VectorSim::scan_beams)
      .def_property_readonly("scan_range", &VectorSim::scan_range)
      .def_property_readonly("width", &VectorSim::width)
      .def_property_readonly("height", &VectorSim::height)
      .def_property_readonly("max_speed", &VectorSim::max_speed)
      .def_property_readonly("model", [](const VectorSim& v) { return dynav::RobotModelName(v.kinematics().model); },
                             "The robot's model: 'grid', 'holonomic' or 'unicycle'.")
      .def_property_readonly("command_high", [](const VectorSim& v) { return CommandHigh(v); },
                             "A continuous robot's largest |action| per component: (max_speed, max_speed) "
                             "holonomic, (max_speed, max_omega) unicycle.")
      .def_property_readonly("max_ticks", [](const VectorSim& v) { return v.world().max_ticks; })
      .def_property_readonly("next_run", &VectorSim::next_run)
      .def("reset", [](VectorSim& v, py::object runs, bool single) {
        if (!PySequence_Check(runs.ptr()) || PyUnicode_Check(runs.ptr()) ||
            PySequence_Size(runs.ptr()) != v.num_envs()) {
          PyErr_Clear();
          throw py::type_error("runs must be a sequence of " + std::to_string(v.num_envs()) +
                               " run indices, got " + Describe(runs));
        }
        std::vector<int> indices;
        for (py::ssize_t i = 0; i < v.num_envs(); ++i)
          indices.push_back(static_cast<int>(IntArg(runs[py::int_(i)], "run", 0, INT_MAX - kMaxEnvs)));
        Outputs out(v, single);
        py::array_t<std::int64_t> run(v.num_envs());
        {
          py::gil_scoped_release release;
          v.Reset(indices, out.Buffers(), run.mutable_data());
        }
        return py::make_tuple(out.Dict(), run);
      }, py::arg("runs"), py::arg("single") = false,
      "Starts env i on run runs[i]; returns (observations, runs).")
      .def("step", [](VectorSim& v, py::object actions) {
        const std::vector<dynav::MoveCommand> commands = ActionsArg(actions, v);
        return Step(v, commands.data(), false);
      }, py::arg("actions"),
      "Plays a tick in every env (next-step autoreset); returns (observations, reward, terminated, "
      "truncated, run, status), status 0 running, 1 reached, 2 crashed, 3 timeout, 4 invalid (not from step, which refuses an action outside max_speed).")
      .def("step_one", [](VectorSim& v, py::object action) {
        if (v.num_envs() != 1) throw py::value_error("step_one needs num_envs == 1");
        if (!v.continuous()) {
          const dynav::MoveCommand c = CommandArg(action, v.max_speed(), "Env.step");
          return Step(v, &c, true);
        }
        const dynav::MoveCommand c = ContinuousCommandArg(action, v.kinematics().model, "Env.step");
        CheckInActionSpace(v, c, "Env.step's action");
        return Step(v, &c, true);
      }, py::arg("action"), "step for one env, with one action and unbatched observations.")
      .def("ended", [](const VectorSim& v, py::object i) {
        return v.ended(static_cast<int>(IntArg(i, "env", 0, v.num_envs() - 1)));
      }, py::arg("env"))
      .def("record", [](const VectorSim& v, py::object i) {
        return RecordDict(v.last_record(static_cast<int>(IntArg(i, "env", 0, v.num_envs() - 1))));
      }, py::arg("env"), "The runs.csv columns of env's last finished episode.");
}

}  // namespace dynav_python
