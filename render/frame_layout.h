// Where the parts of a figure go in a square image of a given size: the label
// strip on top, the arena fitted and centred below it, and the pixel sizes of
// lines and markers. GL coordinates: pixels, origin at the bottom left.
#pragma once

#include "dynav/frame.h"
#include "dynav/render.h"

namespace dynav {

struct FrameLayout {
  int size = 0;             // image width and height
  int title_font_px = 0;    // label text heights
  int legend_font_px = 0;
  int strip_height = 0;     // label strip, top of the image
  int padding = 0;          // around and between its text lines
  double cell_px = 0;       // pixels per arena unit
  double origin_x = 0;      // arena (0, 0) in GL pixels
  double origin_y = 0;
  double arena_width_px = 0;
  double arena_height_px = 0;
  int wall_px = 0;          // border thickness, outside the arena
  double unit_px = 0;       // one "point": size / 800

  double X(double arena_x) const { return origin_x + arena_x * cell_px; }
  double Y(double arena_y) const { return origin_y + arena_y * cell_px; }
};

// legend_lines: the legend's lines in the label strip (LegendLines).
FrameLayout LayOutFrame(int size, int arena_width, int arena_height, int legend_lines = 1);

// The image pixel (top row first) that holds GL point (x, y).
Pixel ImagePixel(const FrameLayout& layout, double gl_x, double gl_y);

}  // namespace dynav
