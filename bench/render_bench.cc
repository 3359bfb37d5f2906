// Rendering costs: one 800 x 800 figure drawn and written as PNG in steady
// state (target <= 10 ms), and a 200-frame animated GIF of moving obstacles
// (target <= 3 s). Run: build/bench/render_bench (see docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "dynav/render.h"
#include "example_frames.h"

namespace dynav {
namespace {

std::string TempPath(const char* name) {
  return "/tmp/dynav_render_bench_" + std::to_string(getpid()) + "_" + name;
}

void BM_RenderFrame(benchmark::State& state) {
  FrameRenderer renderer(kDefaultFrameSize);
  const FrameSnapshot frame = examples::MovingObstaclesFrame(83, 10);
  Image image = renderer.Render(frame);  // the first frame compiles llvmpipe's shaders
  for (auto _ : state) renderer.Render(frame, &image);
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

void BM_WritePng(benchmark::State& state) {
  FrameRenderer renderer(kDefaultFrameSize);
  const Image image = renderer.Render(examples::MovingObstaclesFrame(83, 10));
  const std::string path = TempPath("frame.png");
  for (auto _ : state) WritePng(image, path);
  std::remove(path.c_str());
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond);

void BM_RenderFramePng(benchmark::State& state) {
  FrameRenderer renderer(kDefaultFrameSize);
  const FrameSnapshot frame = examples::MovingObstaclesFrame(83, 10);
  Image image = renderer.Render(frame);
  const std::string path = TempPath("frame.png");
  for (auto _ : state) {
    renderer.Render(frame, &image);
    WritePng(image, path);
  }
  std::remove(path.c_str());
}
BENCHMARK(BM_RenderFramePng)->Unit(benchmark::kMillisecond);

// 200 ticks of 10 moving obstacles with 40-tick trails, 800 x 800, 4 cs a frame.
void BM_Gif200Frames(benchmark::State& state) {
  FrameRenderer renderer(kDefaultFrameSize);
  Image image = renderer.Render(examples::MovingObstaclesFrame(0, 10));
  const std::string path = TempPath("run.gif");
  for (auto _ : state) {
    GifWriter gif(path, kDefaultFrameSize, kDefaultFrameSize, 4);
    for (int tick = 0; tick < 200; ++tick) {
      renderer.Render(examples::MovingObstaclesFrame(tick, 10), &image);
      gif.AddFrame(image);
    }
    gif.Finish();
  }
  std::remove(path.c_str());
}
BENCHMARK(BM_Gif200Frames)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace dynav

BENCHMARK_MAIN();
