// The GIF's fixed 256-colour palette and the map from RGB to its indices.
// The figure's named colours come first, then their tints over the white
// background (trails, shading, anti-aliased text), a grey ramp and a
// 5 x 5 x 5 colour cube; the last index is the transparent one.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "dynav/render.h"

namespace dynav {

inline constexpr int kPaletteSize = 256;
inline constexpr std::uint8_t kTransparentIndex = 255;

class GifPalette {
 public:
  // Built once (about 0.1 s) and shared: use FigurePalette().
  GifPalette();

  const std::vector<Rgba>& colours() const { return colours_; }  // kPaletteSize

  // The palette index for an opaque RGB colour: exact for every palette
  // colour, nearest (by squared RGB distance) otherwise.
  std::uint8_t IndexOf(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    return lookup_[(r >> 2) << 12 | (g >> 2) << 6 | (b >> 2)];
  }

 private:
  std::vector<Rgba> colours_;
  std::vector<std::uint8_t> lookup_;  // 6 bits per channel
};

// The palette every GifWriter uses.
const GifPalette& FigurePalette();

}  // namespace dynav
