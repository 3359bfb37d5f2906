#include "osmesa_context.h"

#include "gl_library.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include "dynav/render.h"

namespace dynav {
namespace {

// llvmpipe, rasterizing on the calling thread: with worker threads the pixels
// of equal frames are not guaranteed identical, and on 2 cores it is no faster.
// The variables are read when Mesa creates its first screen.
// Done once per process: setenv is not safe against concurrent getenv calls.
void ChooseDeterministicDriver() {
  static const bool chosen = [] {
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    setenv("LP_NUM_THREADS", "0", 1);
    return true;
  }();
  (void)chosen;
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4) {
  ChooseDeterministicDriver();
  const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,    0,
                            OSMESA_STENCIL_BITS,  0,
                            OSMESA_ACCUM_BITS,    0,
                            OSMESA_PROFILE,       OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = Gl().OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    throw RenderError("cannot create an OSMesa off-screen GL context (is libosmesa6 with llvmpipe installed?)");
  }
  context_ = context;
  MakeCurrent();
}

OsmesaContext::~OsmesaContext() {
  if (context_ == nullptr) return;
  const auto context = static_cast<OSMesaContext>(context_);
  if (Gl().OSMesaGetCurrentContext() == context) Gl().OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  Gl().OSMesaDestroyContext(context);
}

void OsmesaContext::MakeCurrent() {
  if (!Gl().OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(),
                         GL_UNSIGNED_BYTE, width_, height_)) {
    throw RenderError("cannot bind the OSMesa context to a " + std::to_string(width_) + " x " +
                      std::to_string(height_) + " buffer");
  }
}

void OsmesaContext::ReadPixels(std::vector<std::uint8_t>* rgba_top_first) {
  Gl().Finish();
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 4;
  rgba_top_first->resize(buffer_.size());
  for (int y = 0; y < height_; ++y) {
    std::memcpy(rgba_top_first->data() + (height_ - 1 - y) * row_bytes,
                buffer_.data() + y * row_bytes, row_bytes);
  }
}

}  // namespace dynav
