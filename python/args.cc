#include "args.h"

#include <cmath>
#include <limits>
#include <utility>

namespace dynav_python {

std::string Describe(py::handle value) {
  std::string text;
  try {
    text = py::repr(value).cast<std::string>();
  } catch (const py::error_already_set&) {
    text = "<unprintable>";
  }
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text + " (" + std::string(Py_TYPE(value.ptr())->tp_name) + ")";
}

namespace {

// Python's bool and numpy's: truth values, not counts or velocities.
bool IsBool(py::handle value) {
  if (PyBool_Check(value.ptr())) return true;
  const std::string type = Py_TYPE(value.ptr())->tp_name;
  return type == "numpy.bool_" || type == "numpy.bool";
}

}  // namespace

long long IntArg(py::handle value, const std::string& name, long long lo, long long hi) {
  if (IsBool(value) || !PyIndex_Check(value.ptr()))
    throw py::type_error(name + " must be an integer, got " + Describe(value));
  const py::int_ number = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!number) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(number.ptr(), &overflow);
  if (overflow != 0 || v < lo || v > hi)
    throw py::value_error(name + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + Describe(value));
  return v;
}

double FloatArg(py::handle value, const std::string& name) {
  if (IsBool(value) || PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()) ||
      !(PyFloat_Check(value.ptr()) || PyIndex_Check(value.ptr()) ||
        (Py_TYPE(value.ptr())->tp_as_number && Py_TYPE(value.ptr())->tp_as_number->nb_float)))
    throw py::type_error(name + " must be a number, got " + Describe(value));
  const double v = PyFloat_AsDouble(value.ptr());
  if (v == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  if (!std::isfinite(v)) throw py::value_error(name + " must be finite, got " + Describe(value));
  return v;
}

std::string StrArg(py::handle value, const std::string& name) {
  if (!PyUnicode_Check(value.ptr())) throw py::type_error(name + " must be a str, got " + Describe(value));
  return value.cast<std::string>();
}

WorldPtr WorldArg(py::handle value, const std::string& name) {
  const py::object type = py::module_::import("dynav._core").attr("World");
  if (!py::isinstance(value, type))
    throw py::type_error(name + " must be a dynav.World (from dynav.load_world, World.from_yaml or "
                         "World.from_dict), got " + Describe(value));
  return value.cast<WorldPtr>();
}

namespace {

// One velocity component: an integer, or a float that is one (1.0, not 1.7),
// within [-bound, bound]; bound_name says what the bound is.
int Component(py::handle item, const char* axis, int max_speed, int bound, const char* bound_name,
              const std::string& context) {
  const std::string expected = std::string(", expected an integer in [-") + std::to_string(max_speed) +
                               ", " + std::to_string(max_speed) + "]";
  long long v = 0;
  if (IsBool(item)) {
    throw py::type_error(context + ": " + axis + " is " + Describe(item) + expected);
  } else if (PyIndex_Check(item.ptr())) {
    int overflow = 0;
    const py::int_ number = py::reinterpret_steal<py::int_>(PyNumber_Index(item.ptr()));
    if (!number) throw py::error_already_set();
    v = PyLong_AsLongLongAndOverflow(number.ptr(), &overflow);
    if (overflow != 0) v = std::numeric_limits<long long>::max();
  } else if (PyFloat_Check(item.ptr()) || (py::hasattr(item, "__float__") && !PyUnicode_Check(item.ptr()))) {
    const double f = PyFloat_AsDouble(item.ptr());
    if (f == -1.0 && PyErr_Occurred()) throw py::error_already_set();
    if (!std::isfinite(f) || f != std::floor(f))
      throw py::value_error(context + ": " + axis + " is " + Describe(item) + expected);
    v = std::fabs(f) > 1e18 ? std::numeric_limits<long long>::max() : static_cast<long long>(f);
  } else {
    throw py::type_error(context + ": " + axis + " is " + Describe(item) + expected);
  }
  if (v < -bound || v > bound)
    throw py::value_error(context + ": " + axis + " = " + py::str(item).cast<std::string>() +
                          " lies outside [-" + std::to_string(bound) + ", " + std::to_string(bound) + "] (" +
                          bound_name + ")");
  return static_cast<int>(v);
}

// The two items of a pair, or TypeError naming what was expected. A str is
// a sequence too: "11" must not become (1, 1).
std::pair<py::object, py::object> Pair(py::handle value, const std::string& expected, const std::string& context) {
  const bool pair = !PyUnicode_Check(value.ptr()) && !PyBytes_Check(value.ptr()) &&
                    !PyDict_Check(value.ptr()) && PySequence_Check(value.ptr()) &&
                    PySequence_Size(value.ptr()) == 2;
  if (PyErr_Occurred()) PyErr_Clear();  // a sequence without a length
  if (!pair) throw py::type_error(context + ": expected " + expected + ", got " + Describe(value));
  py::object first = py::reinterpret_steal<py::object>(PySequence_GetItem(value.ptr(), 0));
  py::object second = py::reinterpret_steal<py::object>(PySequence_GetItem(value.ptr(), 1));
  if (!first || !second) throw py::error_already_set();
  return {std::move(first), std::move(second)};
}

dynav::MoveCommand Move(py::handle value, int max_speed, int bound, const char* bound_name,
                        const std::string& context) {
  const auto [vx, vy] = Pair(value, "a move (vx, vy) of two integers", context);
  return {Component(vx, "vx", max_speed, bound, bound_name, context),
          Component(vy, "vy", max_speed, bound, bound_name, context)};
}

}  // namespace

dynav::MoveCommand ContinuousCommandArg(py::handle value, dynav::RobotModel model, const std::string& context) {
  const bool unicycle = model == dynav::RobotModel::kUnicycle;
  const auto [a, b] = Pair(value, unicycle ? "a twist (speed, omega) of two numbers" : "a velocity (vx, vy) of two numbers",
                           context);
  const double first = FloatArg(a, context + ": " + (unicycle ? "speed" : "vx"));
  const double second = FloatArg(b, context + ": " + (unicycle ? "omega" : "vy"));
  return unicycle ? dynav::MoveCommand::Twist(first, second) : dynav::MoveCommand::Velocity(dynav::Vec2(first, second));
}

dynav::MoveCommand CommandArg(py::handle value, int max_speed, const std::string& context) {
  return Move(value, max_speed, max_speed, "the robot's max_speed", context);
}

dynav::MoveCommand MoveArg(py::handle value, int max_speed, const std::string& context) {
  return Move(value, max_speed, std::numeric_limits<int>::max(), "a move dynav can hold", context);
}

}  // namespace dynav_python
