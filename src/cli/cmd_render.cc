// dynav render: draw one run off-screen (figure PNG, frames, GIF).
#include <cstdio>
#include <filesystem>

#include "base/number_format.h"
#include "cli/arg_parser.h"
#include "cli/plugin_option.h"
#ifdef DYNAV_HAVE_RENDER
#include "cli/run_figures.h"
#endif
#include "cli/world_outputs.h"
#include "dynav/batch.h"
#include "dynav/input_error.h"
#include "dynav/render.h"  // kDefaultFrameSize, for --help in every build
#include "dynav/world_loader.h"

namespace dynav::cli {
namespace {

int RenderCommand(const Args& args) {
  ArgParser parser("render WORLD.yaml [--run K] [--planner P] [options]",
                   "Simulates run K of the world with planner P and draws it off-screen\n"
                   "(OSMesa): DIR/NAME/P-runK.png, like the paper's Figs. 4-7 (grid, static\n"
                   "cells, obstacle trails, robot path, start, goal, local scope, B's\n"
                   "repulsion shading, C's predictions, outcome; this last frame draws the\n"
                   "obstacles where the run ended); with --frames every N-th tick as\n"
                   "DIR/NAME/P-runK-frames/TICK.png, with --gif DIR/NAME/P-runK.gif.");
  long long run = 0, size = kDefaultFrameSize, every = 1;
  std::string planner_name, out = "out";
  bool frames = false, gif = false;
  parser.AddInt("-r,--run", &run, "K", "run index, 0-based", 0, 100000000);
  parser.AddString("-p,--planner", &planner_name, "P", "planner name (default: the world's first)");
  parser.AddString("-o,--out", &out, "DIR", "output folder");
  parser.AddInt("--size", &size, "PX", "image width and height in pixels", 64, 4096);
  parser.AddFlag("--frames", &frames, "also write every N-th frame as PNG");
  parser.AddFlag("--gif", &gif, "also write an animated GIF");
  parser.AddInt("--every", &every, "N", "draw every N-th tick in frames and GIF; needs --frames or --gif", 1,
                1000000);
  std::string path;
  std::vector<std::string> plugins;
  AddPluginOption(&parser, &plugins);
  parser.AddPositional("WORLD.yaml", &path, "the world file");
  if (!parser.Parse(args)) return kExitOk;
  LoadPlugins(plugins);
  if (path.empty()) throw InputError("dynav", "render needs a WORLD.yaml (see dynav render --help)");
  if (parser.Given("--every") && !frames && !gif)
    throw InputError("dynav", "--every N chooses the ticks of --frames and --gif; give one of them "
                              "(see dynav render --help)");

#ifndef DYNAV_HAVE_RENDER
  // Built with -DDYNAV_BUILD_RENDER=OFF: the command and its options stay, so
  // that --help reads the same and the message is one line.
  throw InputError("dynav", "this dynav was built without its renderer (DYNAV_BUILD_RENDER=OFF): "
                            "render draws nothing");
#else
  const WorldDef world = LoadWorld(path);
  const std::vector<PlannerDef> planners =
      SelectPlanners(world, planner_name.empty() ? std::vector<std::string>{} : std::vector<std::string>{planner_name});
  if (planners.empty()) throw InputError(path, "the world has no planner to render");

  FigureOptions options;
  options.size_px = static_cast<int>(size);
  options.frames = frames;
  options.gif = gif;
  options.every = static_cast<int>(every);
  try {
    FrameRenderer renderer(options.size_px);
    const std::string folder = (std::filesystem::path(out) / world.name).string();
    // Staged beside the folder, then moved in with a manifest of their own;
    // the folder's other files (a run's outputs and manifest.json) stay.
    OutputSet set(folder, OutputSet::OldFiles::kKeep);
    const RunFigures drawn = DrawRun(world, planners[0], static_cast<int>(run), options, &renderer, set.staging());
    Manifest manifest;
    manifest.command = "render";
    manifest.sources = WorldSources(world);
    const std::string stem = planners[0].name + "-run" + std::to_string(run);
    StageManifest(&set, "", manifest, stem + ".manifest.json");
    auto final_path = [&, staging = set.staging()](const std::string& staged) {
      return (std::filesystem::path(folder) / std::filesystem::path(staged).lexically_relative(staging)).string();
    };
    set.Commit();
    std::printf("%s run %lld, planner %s: %s after %d iterations, distance %s\n", world.name.c_str(), run,
                planners[0].name.c_str(), OutcomeName(drawn.record.outcome), drawn.record.iterations,
                FormatFixed(drawn.record.distance, 4).c_str());
    std::printf("  figure %s\n", final_path(drawn.figure_path).c_str());
    if (gif) std::printf("  gif    %s (%d frames)\n", final_path(drawn.gif_path).c_str(), drawn.frame_count);
    if (frames) std::printf("  frames %s/%s-frames/\n", folder.c_str(), stem.c_str());
  } catch (const RenderError& e) {
    std::fprintf(stderr, "dynav: render error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitOk;
#endif
}

const CommandRegistration kRenderRegistration(
    {"render", "draw a run off-screen: figure PNG, frames, animated GIF", RenderCommand});

}  // namespace
}  // namespace dynav::cli
