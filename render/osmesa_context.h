// An OSMesa off-screen GL context with its own RGBA colour buffer (llvmpipe,
// compatibility profile, so fixed-function drawing works).
#pragma once

#include <cstdint>
#include <vector>

namespace dynav {

class OsmesaContext {
 public:
  // Throws RenderError when OSMesa cannot create or bind the context.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Binds the context and its buffer to this thread; call before drawing.
  void MakeCurrent();

  // Waits for the drawing to finish and copies the buffer, rows top first.
  void ReadPixels(std::vector<std::uint8_t>* rgba_top_first);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  void* context_ = nullptr;            // OSMesaContext
  std::vector<std::uint8_t> buffer_;   // rows bottom first, as GL writes them
};

}  // namespace dynav
