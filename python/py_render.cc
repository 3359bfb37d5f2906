// dynav._core.Renderer: an env's frame drawn by the OSMesa renderer (the
// one dynav render uses) as an (H, W, 3) uint8 array, for Env.render().
#include <pybind11/numpy.h>

#include "bindings.h"
#include "dynav/render.h"
#include "vector_sim.h"

namespace dynav_python {

void BindRender(py::module_& m) {
  py::class_<dynav::FrameRenderer>(m, "Renderer")
      .def(py::init([](py::object size) {
             return std::make_unique<dynav::FrameRenderer>(static_cast<int>(IntArg(size, "size", 64, 4096)));
           }),
           py::arg("size") = 400, "An off-screen renderer of size x size pixels.")
      .def("render", [](dynav::FrameRenderer& r, const VectorSim& v, py::object env) {
        const dynav::FrameSnapshot* frame = v.frame(static_cast<int>(IntArg(env, "env", 0, v.num_envs() - 1)));
        if (frame == nullptr) throw py::value_error("no frame: make the env with render_mode='rgb_array' and reset it");
        const dynav::Image image = r.Render(*frame);
        py::array_t<std::uint8_t> out({image.height, image.width, 3});
        std::uint8_t* rgb = out.mutable_data();
        const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
        for (std::size_t p = 0; p < pixels; ++p)
          for (int c = 0; c < 3; ++c) rgb[3 * p + c] = image.pixels[4 * p + c];  // RGBA to RGB
        return out;
      }, py::arg("vector_sim"), py::arg("env"));
}

}  // namespace dynav_python
