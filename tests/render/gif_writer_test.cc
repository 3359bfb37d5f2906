#include <gif_lib.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <iterator>
#include <memory>
#include <vector>
#include <filesystem>
#include <fstream>
#include <string>

#include "dynav/render.h"
#include "example_frames.h"
#include "render/temp_folder.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;

// Writes `frames` frames of the moving-obstacles example at 200 x 200.
void WriteExampleGif(const std::string& path, int frames, int delay_cs) {
  FrameRenderer renderer(200);
  GifWriter gif(path, 200, 200, delay_cs);
  for (int tick = 0; tick < frames; ++tick) {
    gif.AddFrame(renderer.Render(examples::MovingObstaclesFrame(tick)));
  }
  gif.Finish();
}

struct GifDeleter {
  void operator()(GifFileType* gif) const { DGifCloseFile(gif, nullptr); }
};
using GifPtr = std::unique_ptr<GifFileType, GifDeleter>;

GifPtr Slurp(const std::string& path) {
  int error = 0;
  GifPtr gif(DGifOpenFileName(path.c_str(), &error));
  EXPECT_NE(gif, nullptr) << GifErrorString(error);
  if (gif != nullptr) EXPECT_EQ(DGifSlurp(gif.get()), GIF_OK) << GifErrorString(gif->Error);
  return gif;
}

// Writes the example GIF into folder and reads it back.
GifPtr WriteAndSlurp(const TempFolder& folder, int frames, int delay_cs) {
  const std::string path = folder.File("run.gif");
  WriteExampleGif(path, frames, delay_cs);
  return Slurp(path);
}

// The NETSCAPE2.0 loop count, or -1 when the extension is missing.
int LoopCount(const ExtensionBlock* blocks, int count) {
  for (int i = 0; i + 1 < count; ++i) {
    const ExtensionBlock& app = blocks[i];
    const ExtensionBlock& data = blocks[i + 1];
    if (app.Function == APPLICATION_EXT_FUNC_CODE && app.ByteCount == 11 &&
        std::memcmp(app.Bytes, "NETSCAPE2.0", 11) == 0 &&
        data.Function == CONTINUE_EXT_FUNC_CODE && data.ByteCount == 3 && data.Bytes[0] == 1) {
      return data.Bytes[1] | data.Bytes[2] << 8;
    }
  }
  return -1;
}

TEST(GifWriterTest, ReadsBackAsALoopingGif89aWithEveryFrame) {
  const TempFolder folder("gif_read");
  GifPtr gif = WriteAndSlurp(folder, 12, 7);
  ASSERT_NE(gif, nullptr);
  std::ifstream in(folder.File("run.gif"), std::ios::binary);
  char header[6];
  in.read(header, 6);
  EXPECT_EQ(std::string(header, 6), "GIF89a");
  EXPECT_EQ(gif->SWidth, 200);
  EXPECT_EQ(gif->SHeight, 200);
  ASSERT_EQ(gif->ImageCount, 12);
  const SavedImage& first = gif->SavedImages[0];
  EXPECT_EQ(LoopCount(first.ExtensionBlocks, first.ExtensionBlockCount), 0);
  for (int i = 0; i < gif->ImageCount; ++i) {
    GraphicsControlBlock control;
    ASSERT_EQ(DGifSavedExtensionToGCB(gif.get(), i, &control), GIF_OK);
    EXPECT_EQ(control.DelayTime, 7);
    EXPECT_EQ(control.DisposalMode, DISPOSE_DO_NOT);
  }
}

TEST(GifWriterTest, LaterFramesStoreOnlyTheChangedRectangle) {
  const TempFolder folder("gif_delta");
  GifPtr gif = WriteAndSlurp(folder, 4, 10);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(gif->ImageCount, 4);
  EXPECT_EQ(gif->SavedImages[0].ImageDesc.Width, 200);
  EXPECT_EQ(gif->SavedImages[0].ImageDesc.Height, 200);
  for (int i = 1; i < 4; ++i) {
    const GifImageDesc& desc = gif->SavedImages[i].ImageDesc;
    EXPECT_LT(desc.Width * desc.Height, 200 * 200) << "frame " << i;
    GraphicsControlBlock control;
    ASSERT_EQ(DGifSavedExtensionToGCB(gif.get(), i, &control), GIF_OK);
    EXPECT_NE(control.TransparentColor, NO_TRANSPARENT_COLOR);
  }
}

TEST(GifWriterTest, FigureColoursAreInThePaletteExactly) {
  const TempFolder folder("gif_palette");
  GifPtr gif = WriteAndSlurp(folder, 1, 10);
  ASSERT_NE(gif, nullptr);
  const ColorMapObject* map = gif->SColorMap;
  ASSERT_NE(map, nullptr);
  auto has = [&](Rgba c) {
    for (int i = 0; i < map->ColorCount; ++i) {
      const GifColorType& e = map->Colors[i];
      if (e.Red == c.r && e.Green == c.g && e.Blue == c.b) return true;
    }
    return false;
  };
  for (Rgba c : {kBackgroundColour, kGridColour, kWallColour, kStaticCellColour, kObstacleColour,
                 kRobotColour, kRobotPathColour, kStartColour, kGoalColour, kScopeColour,
                 BlendOver(kRepulsionColour, kBackgroundColour)}) {
    EXPECT_TRUE(has(c)) << int(c.r) << "," << int(c.g) << "," << int(c.b);
  }
}

TEST(GifWriterTest, UnwritablePathThrowsAndLeavesNoFile) {
  EXPECT_THROW(GifWriter("/nonexistent/dir/x.gif", 64, 64, 10), RenderError);
  EXPECT_FALSE(fs::exists("/nonexistent/dir/x.gif"));
}

TEST(GifWriterTest, UnfinishedWriterLeavesNoFile) {
  const TempFolder folder("gif_unfinished");
  {
    FrameRenderer renderer(128);
    GifWriter gif(folder.File("run.gif"), 128, 128, 10);
    gif.AddFrame(renderer.Render(examples::MovingObstaclesFrame(0)));
    Image wrong = renderer.Render(examples::MovingObstaclesFrame(1));
    wrong.width = 64;
    EXPECT_THROW(gif.AddFrame(wrong), RenderError);
  }
  EXPECT_TRUE(folder.Empty());
}

// Plays the GIF as a viewer would (frames left in place, transparent pixels
// show the one below) and compares each frame with the rendered image: every
// pixel in one of the figure's colours comes back exactly.
TEST(GifWriterTest, PlayedBackFramesShowTheFigureColours) {
  const TempFolder folder("gif_play");
  const int frames = 6;
  GifPtr gif = WriteAndSlurp(folder, frames, 10);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(gif->ImageCount, frames);
  const Rgba named[] = {kBackgroundColour, kGridColour, kWallColour, kObstacleColour,
                        kRobotColour, kRobotPathColour, kStartColour, kGoalColour,
                        kScopeColour, BlendOver(kRepulsionColour, kBackgroundColour)};
  std::vector<GifColorType> screen(200 * 200);
  FrameRenderer renderer(200);
  for (int i = 0; i < frames; ++i) {
    const SavedImage& frame = gif->SavedImages[i];
    GraphicsControlBlock control;
    ASSERT_EQ(DGifSavedExtensionToGCB(gif.get(), i, &control), GIF_OK);
    const GifImageDesc& d = frame.ImageDesc;
    for (int y = 0; y < d.Height; ++y) {
      for (int x = 0; x < d.Width; ++x) {
        const int index = frame.RasterBits[y * d.Width + x];
        if (index == control.TransparentColor) continue;
        screen[(d.Top + y) * 200 + d.Left + x] = gif->SColorMap->Colors[index];
      }
    }
    const Image image = renderer.Render(examples::MovingObstaclesFrame(i));
    int checked = 0;
    for (int p = 0; p < 200 * 200; ++p) {
      const Rgba want = image.At(p % 200, p / 200);
      if (std::find(std::begin(named), std::end(named), want) == std::end(named)) continue;
      ++checked;
      ASSERT_EQ(screen[p].Red, want.r) << "frame " << i << " pixel " << p;
      ASSERT_EQ(screen[p].Green, want.g) << "frame " << i << " pixel " << p;
      ASSERT_EQ(screen[p].Blue, want.b) << "frame " << i << " pixel " << p;
    }
    EXPECT_GT(checked, 200 * 200 / 2);
  }
}

}  // namespace
}  // namespace dynav
