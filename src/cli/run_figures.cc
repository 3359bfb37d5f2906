#include "cli/run_figures.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "dynav/frame_recorder.h"
#include "dynav/simulation.h"

namespace dynav::cli {

RunFigures DrawRun(const WorldDef& world, const PlannerDef& planner, int run,
                   const FigureOptions& options, FrameRenderer* renderer, const std::string& folder) {
  namespace fs = std::filesystem;
  const std::string stem = planner.name + "-run" + std::to_string(run);
  std::error_code ignored;
  fs::create_directories(folder, ignored);
  const fs::path frames_folder = fs::path(folder) / (stem + "-frames");
  if (options.frames) fs::create_directories(frames_folder, ignored);

  RunFigures result;
  std::unique_ptr<GifWriter> gif;
  if (options.gif) {
    result.gif_path = (fs::path(folder) / (stem + ".gif")).string();
    gif = std::make_unique<GifWriter>(result.gif_path, renderer->size(), renderer->size(),
                                      options.gif_delay_cs);
  }
  Image image;
  bool final_frame = false;
  auto sink = [&](const FrameSnapshot& frame) {
    renderer->Render(frame, &image);
    if (options.frames && !final_frame) {
      char name[32];
      std::snprintf(name, sizeof name, "%05d.png", frame.tick);
      WritePng(image, (frames_folder / name).string());
    }
    if (gif) gif->AddFrame(image);
    ++result.frame_count;
  };
  const bool animate = options.frames || options.gif;
  FrameRecorder recorder(world, planner, run, animate ? options.every : 0, [&](const FrameSnapshot& f) {
    if (f.outcome != "running") final_frame = true;
    sink(f);
  });
  result.record = SimulateRun(world, planner, run, &recorder);
  result.figure = image;
  result.figure_path = (fs::path(folder) / (stem + ".png")).string();
  WritePng(result.figure, result.figure_path);
  if (gif) gif->Finish();
  return result;
}

Image SideBySide(const Image& left, const Image& right) {
  Image both;
  both.width = left.width + right.width;
  both.height = std::max(left.height, right.height);
  both.pixels.assign(static_cast<size_t>(both.width) * both.height * 4, 255);
  for (int y = 0; y < both.height; ++y) {
    if (y < left.height)
      std::copy_n(&left.pixels[static_cast<size_t>(y) * left.width * 4], left.width * 4,
                  &both.pixels[static_cast<size_t>(y) * both.width * 4]);
    if (y < right.height)
      std::copy_n(&right.pixels[static_cast<size_t>(y) * right.width * 4], right.width * 4,
                  &both.pixels[(static_cast<size_t>(y) * both.width + left.width) * 4]);
  }
  return both;
}

}  // namespace dynav::cli
