#include "gif_palette.h"

#include <limits>

namespace dynav {
namespace {

constexpr Rgba kNamedColours[] = {
    kBackgroundColour, kGridColour,      kWallColour,        kStaticCellColour,
    kObstacleColour,   kObstacleAlertColour, kRobotPathColour, kRobotColour,
    kStartColour,      kGoalColour,      kScopeColour,       kPlannedPathColour,
    kTextColour,       kReachedColour,   kCrashedColour,     kTimeoutColour,
};

Rgba Opaque(Rgba c) { return Rgba{c.r, c.g, c.b, 255}; }

int Distance(Rgba a, int r, int g, int b) {
  return (a.r - r) * (a.r - r) + (a.g - g) * (a.g - g) + (a.b - b) * (a.b - b);
}

}  // namespace

GifPalette::GifPalette() {
  // In priority order: where two entries share a lookup cell, the earlier wins.
  std::vector<Rgba> exact;
  for (Rgba c : kNamedColours) exact.push_back(c);
  for (Rgba c : kPathOverlayColours) exact.push_back(Opaque(c));
  for (Rgba c : kDiskOverlayColours) exact.push_back(Opaque(c));
  for (Rgba c : kCellOverlayColours) {
    exact.push_back(BlendOver(c, kBackgroundColour));
    exact.push_back(BlendOver(c, kGridColour));
  }
  colours_ = exact;
  for (Rgba c : kNamedColours) {
    for (int alpha : {64, 128, 192}) {
      colours_.push_back(BlendOver(Rgba{c.r, c.g, c.b, static_cast<std::uint8_t>(alpha)},
                                   kBackgroundColour));
    }
  }
  for (int i = 1; i < 16; ++i) {
    const auto v = static_cast<std::uint8_t>(i * 16);
    colours_.push_back(Rgba{v, v, v, 255});
  }
  for (int r = 0; r < 5; ++r) {
    for (int g = 0; g < 5; ++g) {
      for (int b = 0; b < 5; ++b) {
        colours_.push_back(Rgba{static_cast<std::uint8_t>(r * 255 / 4),
                                static_cast<std::uint8_t>(g * 255 / 4),
                                static_cast<std::uint8_t>(b * 255 / 4), 255});
      }
    }
  }
  colours_.resize(kPaletteSize, Rgba{0, 0, 0, 255});  // unused slots, then transparent
  colours_[kTransparentIndex] = Rgba{255, 255, 255, 0};
  const int usable = kTransparentIndex;

  lookup_.resize(1 << 18);
  for (int key = 0; key < (1 << 18); ++key) {
    const int r = ((key >> 12) << 2) + 2;
    const int g = (((key >> 6) & 63) << 2) + 2;
    const int b = ((key & 63) << 2) + 2;
    int best = 0;
    int best_distance = std::numeric_limits<int>::max();
    for (int i = 0; i < usable; ++i) {
      const int d = Distance(colours_[i], r, g, b);
      if (d < best_distance) {
        best = i;
        best_distance = d;
      }
    }
    lookup_[key] = static_cast<std::uint8_t>(best);
  }
  // Exact colours own their lookup cell; the highest priority is written last.
  for (int i = static_cast<int>(exact.size()) - 1; i >= 0; --i) {
    const Rgba c = Opaque(exact[i]);
    lookup_[(c.r >> 2) << 12 | (c.g >> 2) << 6 | (c.b >> 2)] = static_cast<std::uint8_t>(i);
  }
}

const GifPalette& FigurePalette() {
  static const GifPalette palette;
  return palette;
}

}  // namespace dynav
