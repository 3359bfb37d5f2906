#include "frame_layout.h"

#include <algorithm>
#include <cmath>

namespace dynav {

FrameLayout LayOutFrame(int size, int arena_width, int arena_height, int legend_lines) {
  FrameLayout layout;
  layout.size = size;
  layout.unit_px = size / 800.0;
  layout.title_font_px = std::max(8, static_cast<int>(std::lround(18 * layout.unit_px)));
  layout.legend_font_px = std::max(7, static_cast<int>(std::lround(14 * layout.unit_px)));
  // The title and the legend's lines with padding; the font's line height
  // is about 1.2 em.
  layout.padding = std::max(2, static_cast<int>(std::lround(8 * layout.unit_px)));
  const int lines = std::max(1, legend_lines);
  layout.strip_height = layout.padding * 3 + (lines - 1) * layout.padding / 2 +
                        (layout.title_font_px + layout.legend_font_px * lines) * 6 / 5;
  layout.wall_px = std::max(2, static_cast<int>(std::lround(3 * layout.unit_px)));

  const int margin = std::max(layout.wall_px + 2, static_cast<int>(std::lround(16 * layout.unit_px)));
  const double free_width = size - 2.0 * margin;
  const double free_height = size - layout.strip_height - 2.0 * margin;
  const int width = std::max(arena_width, 1);
  const int height = std::max(arena_height, 1);
  layout.cell_px = std::max(0.0, std::min(free_width / width, free_height / height));
  layout.arena_width_px = width * layout.cell_px;
  layout.arena_height_px = height * layout.cell_px;
  layout.origin_x = std::floor((size - layout.arena_width_px) / 2);
  layout.origin_y = std::floor(margin + (free_height - layout.arena_height_px) / 2);
  return layout;
}

Pixel ImagePixel(const FrameLayout& layout, double gl_x, double gl_y) {
  return Pixel{static_cast<int>(std::floor(gl_x)),
               layout.size - 1 - static_cast<int>(std::floor(gl_y))};
}

}  // namespace dynav
