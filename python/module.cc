// The extension module dynav._core (docs/EMBEDDING.md): World, Simulation,
// run and VectorSim over the C++ library. python/dynav/ is the package
// around it (Env, VectorEnv, spaces).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "dynav/input_error.h"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "dynav's C++ core (docs/EMBEDDING.md); import dynav, not this.";
  static py::exception<dynav::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const dynav::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });
  dynav_python::BindWorld(m);
  dynav_python::BindSimulation(m);
  dynav_python::BindRun(m);
  dynav_python::BindVectorSim(m);
  dynav_python::BindBench(m);
#ifdef DYNAV_PYTHON_RENDER
  dynav_python::BindRender(m);
#endif
}
