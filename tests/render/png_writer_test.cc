#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dynav/render.h"
#include "example_frames.h"
#include "render/temp_folder.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(PngWriterTest, FileReadsBackWithLibpng) {
  const TempFolder folder("png_read");
  FrameRenderer renderer(320);
  const Image image = renderer.Render(examples::MovingObstaclesFrame(20));
  const std::string path = folder.File("frame.png");
  WritePng(image, path);

  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&read, path.c_str())) << read.message;
  EXPECT_EQ(read.width, 320u);
  EXPECT_EQ(read.height, 320u);
  read.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(read));
  ASSERT_TRUE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr)) << read.message;
  EXPECT_EQ(pixels, image.pixels);
}

TEST(PngWriterTest, EqualSnapshotsGiveByteIdenticalFiles) {
  const TempFolder folder("png_same");
  FrameRenderer renderer(400);
  const FrameSnapshot frame = examples::MovingObstaclesFrame(75, 10);
  WritePng(renderer.Render(frame), folder.File("a.png"));
  WritePng(renderer.Render(frame), folder.File("b.png"));
  const std::string a = ReadBytes(folder.File("a.png"));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, ReadBytes(folder.File("b.png")));
}

TEST(PngWriterTest, UnwritablePathThrowsAndLeavesNoFile) {
  FrameRenderer renderer(128);
  const Image image = renderer.Render(examples::MovingObstaclesFrame(5));
  EXPECT_THROW(WritePng(image, "/nonexistent/dir/x.png"), RenderError);
  EXPECT_FALSE(fs::exists("/nonexistent/dir/x.png"));
}

TEST(PngWriterTest, ReplacesAnExistingFileAndLeavesNoTemporary) {
  const TempFolder folder("png_replace");
  const std::string path = folder.File("frame.png");
  std::ofstream(path) << "old";
  FrameRenderer renderer(128);
  WritePng(renderer.Render(examples::MovingObstaclesFrame(5)), path);
  EXPECT_EQ(ReadBytes(path).substr(1, 3), "PNG");
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(folder.path())) entries += entry.exists();
  EXPECT_EQ(entries, 1);
}

TEST(PngWriterTest, MalformedImageThrowsAndLeavesNoFile) {
  const TempFolder folder("png_bad");
  Image image;
  image.width = 10;
  image.height = 10;
  EXPECT_THROW(WritePng(image, folder.File("bad.png")), RenderError);
  EXPECT_TRUE(folder.Empty());
}

}  // namespace
}  // namespace dynav
