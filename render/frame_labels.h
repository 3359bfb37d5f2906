// The label strip of a figure: world, planner, run, iteration and outcome on
// the first line, a legend of the picture's elements on the second. Drawn on
// the CPU into the image after the GL read-back.
#pragma once

#include "dynav/frame.h"
#include "dynav/render.h"
#include "frame_layout.h"
#include "text_drawer.h"

namespace dynav {

// The colour in which an outcome ("reached", "crashed", "timeout") is written.
Rgba OutcomeColour(const std::string& outcome);

// The colour of one of frame.overlays: the n-th overlay of its kind takes
// the n-th colour of its kind's list (dynav/render.h), cycling.
Rgba OverlayColour(const FrameSnapshot& frame, const Overlay& overlay);

// How many lines the frame's legend takes in layout's width: the layout's
// legend_lines for that frame (LayOutFrame).
int LegendLines(const FrameSnapshot& frame, const FrameLayout& layout, TextDrawer* legend);

void DrawLabels(const FrameSnapshot& frame, const FrameLayout& layout, TextDrawer* title,
                TextDrawer* legend, Image* image);

}  // namespace dynav
