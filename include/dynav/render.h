// Off-screen drawing of FrameSnapshots into figures like the paper's Figs. 4-7,
// and writing them as PNG files and looping animated GIFs. No GL, png, gif or
// FreeType type appears here; they stay inside render/.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynav/frame.h"
#include "dynav/geometry.h"

namespace dynav {

// An expected rendering failure: no OSMesa context, no font, unwritable path.
// The command line prints what() and exits with status 1.
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

// One 8-bit RGBA colour.
struct Rgba {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  friend bool operator==(Rgba x, Rgba y) {
    return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
  }
  friend bool operator!=(Rgba x, Rgba y) { return !(x == y); }
};

// The figure's colours. Every opaque one is drawn exactly; translucent ones
// (alpha < 255) are blended over what lies below (see BlendOver).
inline constexpr Rgba kBackgroundColour{255, 255, 255, 255};  // page and arena
inline constexpr Rgba kGridColour{221, 221, 221, 255};        // 1-cell grid lines
inline constexpr Rgba kWallColour{0, 0, 0, 255};              // arena border
inline constexpr Rgba kStaticCellColour{85, 85, 85, 255};     // blocked map cells
inline constexpr Rgba kObstacleColour{214, 39, 40, 255};      // obstacle disks
inline constexpr Rgba kObstacleAlertColour{120, 0, 0, 255};   // ring: on collision course
inline constexpr Rgba kTrailColour{214, 39, 40, 150};         // newest trail segment
inline constexpr Rgba kAgentGoalLineColour{214, 39, 40, 60};  // a crowd agent to its goal (cross: kObstacleColour)
inline constexpr Rgba kRobotPathColour{31, 119, 180, 255};    // path so far
inline constexpr Rgba kRobotColour{0, 60, 170, 255};          // robot disk
inline constexpr Rgba kStartColour{44, 160, 44, 255};         // start square
inline constexpr Rgba kGoalColour{255, 165, 0, 255};          // goal star
inline constexpr Rgba kScopeColour{148, 103, 189, 255};       // local scope outline
inline constexpr Rgba kRepulsionColour{0, 200, 0, 90};        // B's shaded cells
inline constexpr Rgba kPlannedPathColour{120, 180, 255, 255}; // dashed plan
inline constexpr Rgba kPredictedColour{227, 119, 194, 255};   // C's predicted obstacle paths
inline constexpr Rgba kFieldOfViewColour{255, 200, 40, 45};    // the sensor's cone or circle
inline constexpr Rgba kBeamColour{120, 120, 120, 90};          // a lidar beam to the map or its range
inline constexpr Rgba kBeamHitColour{255, 127, 14, 200};       // a lidar beam to an obstacle
inline constexpr Rgba kEstimateColour{0, 128, 128, 255};       // ring: what the planner sensed

// The colours of a planner's overlays (dynav/overlay.h): the n-th overlay of
// a kind in a frame takes the n-th colour of its kind, cycling. The first of
// each are the paper planners' (B's shading and rings, C's predictions).
inline constexpr Rgba kCellOverlayColours[] = {kRepulsionColour, {255, 190, 0, 90}, {0, 150, 255, 90}};
inline constexpr Rgba kPathOverlayColours[] = {kPredictedColour, {23, 190, 207, 255}, {140, 86, 75, 255}};
inline constexpr Rgba kDiskOverlayColours[] = {kObstacleAlertColour, {255, 127, 14, 255}, {44, 44, 160, 255}};
inline constexpr Rgba kTextColour{0, 0, 0, 255};
inline constexpr Rgba kReachedColour{0, 140, 0, 255};
inline constexpr Rgba kCrashedColour{200, 0, 0, 255};
inline constexpr Rgba kTimeoutColour{128, 128, 128, 255};

// The opaque colour of `over` (alpha as coverage) blended onto opaque `under`,
// rounded to nearest: what a translucent element looks like on the arena.
constexpr Rgba BlendOver(Rgba over, Rgba under) {
  auto mix = [&](int o, int u) {
    return static_cast<std::uint8_t>((o * over.a + u * (255 - over.a) + 127) / 255);
  };
  return Rgba{mix(over.r, under.r), mix(over.g, under.g), mix(over.b, under.b), 255};
}

// An RGBA picture, rows top first, 4 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // size width * height * 4

  Rgba At(int x, int y) const {
    const std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
    return Rgba{p[0], p[1], p[2], p[3]};
  }
};

// A pixel of an Image: column x from the left, row y from the top.
struct Pixel {
  int x = 0;
  int y = 0;
};

inline constexpr int kDefaultFrameSize = 800;  // pixels, square

// Draws FrameSnapshots with OpenGL into an OSMesa off-screen buffer (llvmpipe,
// single-threaded so that equal snapshots give byte-identical images). The
// picture is square: a label strip (world, planner, run, iteration, outcome,
// legend) on top and the arena, fitted and centred, below it.
class FrameRenderer {
 public:
  // Throws RenderError when the GL context or the font cannot be created.
  explicit FrameRenderer(int size_px = kDefaultFrameSize);
  ~FrameRenderer();
  FrameRenderer(FrameRenderer&&) noexcept;
  FrameRenderer& operator=(FrameRenderer&&) noexcept;
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  int size() const;

  Image Render(const FrameSnapshot& frame);
  // The same into *image, reusing its storage (faster for many frames).
  void Render(const FrameSnapshot& frame, Image* image);

  // The image pixel on which arena point p (arena units) of `frame` is drawn.
  Pixel PixelAt(const FrameSnapshot& frame, const Vec2& p) const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The labels of the figure's legend, left to right: the elements every
// planner has (in the final frame "obstacle at the end + trail", since it
// draws the obstacles where the run ended), then the label of each of the
// planner's overlays (frame.overlays), e.g. B's "repulsion" and "collision
// course", C's "predicted".
std::vector<std::string> FrameLegend(const FrameSnapshot& frame);

// Writes image as an 8-bit RGB PNG (zlib level 1, no row filters). The file
// appears complete or not at all. Throws RenderError when it cannot be written.
void WritePng(const Image& image, const std::string& path);

// Writes a looping animated GIF89a, frame by frame. Frames share one fixed
// palette that holds the figure's colours; after the first, each frame stores
// only the rectangle that changed, with unchanged pixels transparent. The file
// appears at Finish(); a writer destroyed before Finish() leaves no file.
class GifWriter {
 public:
  // delay_cs: display time of each frame in centiseconds. Throws RenderError.
  GifWriter(const std::string& path, int width, int height, int delay_cs);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  // image must have the size given at construction.
  void AddFrame(const Image& image);
  // Writes the trailer and moves the file into place. Throws RenderError.
  void Finish();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynav
