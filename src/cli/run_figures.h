// Drawing one run: its figure (like the paper's Figs. 4-7), and optionally
// every frame and an animated GIF. Shared by `dynav render` and `dynav paper`.
#pragma once

#include <string>

#include "dynav/render.h"
#include "dynav/run_record.h"
#include "dynav/world_def.h"

namespace dynav::cli {

struct FigureOptions {
  int size_px = kDefaultFrameSize;
  bool frames = false;  // also every `every`-th frame as PNG
  bool gif = false;     // also an animated GIF of every `every`-th frame
  int every = 1;
  int gif_delay_cs = 8;
};

struct RunFigures {
  RunRecord record;
  Image figure;               // the final frame
  std::string figure_path;    // where it was written
  std::string gif_path;       // empty unless asked for
  int frame_count = 0;        // frames written or put in the GIF
};

// Simulates run `run` of world with planner, drawing as it goes. Files go to
// folder: PLANNER-runK.png, PLANNER-runK.gif, PLANNER-runK-frames/NNNNN.png.
// Throws RenderError when drawing or writing fails.
RunFigures DrawRun(const WorldDef& world, const PlannerDef& planner, int run,
                   const FigureOptions& options, FrameRenderer* renderer, const std::string& folder);

// Two figures side by side (A beside B, as the paper pairs them).
Image SideBySide(const Image& left, const Image& right);

}  // namespace dynav::cli
