// GifWriter: a looping GIF89a with one fixed palette and delta frames (the
// changed rectangle only, unchanged pixels transparent, frames left in place).
#include <gif_lib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "dynav/atomic_file.h"
#include "dynav/render.h"
#include "gif_palette.h"

namespace dynav {
namespace {

int WriteToFile(GifFileType* gif, const GifByteType* bytes, int length) {
  return static_cast<int>(std::fwrite(bytes, 1, length, static_cast<std::FILE*>(gif->UserData)));
}

// The smallest rectangle holding every pixel in which two equal-sized RGBA
// pictures differ; width 0 when they are equal.
struct Rect {
  int left = 0;
  int top = 0;
  int width = 0;
  int height = 0;
};

Rect ChangedRect(const std::vector<std::uint8_t>& before, const std::vector<std::uint8_t>& after,
                 int width, int height) {
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  int top = height;
  int bottom = -1;
  int left = width;
  int right = -1;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* a = before.data() + y * row_bytes;
    const std::uint8_t* b = after.data() + y * row_bytes;
    if (std::memcmp(a, b, row_bytes) == 0) continue;
    top = std::min(top, y);
    bottom = y;
    int x0 = 0;
    while (std::memcmp(a + x0 * 4, b + x0 * 4, 4) == 0) ++x0;
    int x1 = width - 1;
    while (std::memcmp(a + x1 * 4, b + x1 * 4, 4) == 0) --x1;
    left = std::min(left, x0);
    right = std::max(right, x1);
  }
  if (bottom < 0) return Rect{};
  return Rect{left, top, right - left + 1, bottom - top + 1};
}

// Closes a GIF that was not finished (writing its trailer to the temporary file,
// which AtomicFile then removes).
struct GifCloser {
  void operator()(GifFileType* gif) const { EGifCloseFile(gif, nullptr); }
};

}  // namespace

class GifWriter::Impl {
 public:
  Impl(const std::string& path, int width, int height, int delay_cs)
      : output_(path), width_(width), height_(height), delay_cs_(delay_cs) {
    int error = 0;
    gif_.reset(EGifOpen(output_.file(), WriteToFile, &error));
    if (gif_ == nullptr) Fail(GifErrorString(error));
    EGifSetGifVersion(gif_.get(), true);

    std::vector<GifColorType> colours;
    for (const Rgba& c : FigurePalette().colours()) colours.push_back(GifColorType{c.r, c.g, c.b});
    ColorMapObject* map = GifMakeMapObject(kPaletteSize, colours.data());
    const int status = EGifPutScreenDesc(gif_.get(), width, height, 8, 0, map);  // copies the map
    GifFreeMapObject(map);
    Check(status);

    // NETSCAPE2.0 application extension: sub-block 1, loop count 0 (forever).
    const GifByteType kApplication[] = "NETSCAPE2.0";
    const GifByteType kLoopForever[] = {1, 0, 0};
    Check(EGifPutExtensionLeader(gif_.get(), APPLICATION_EXT_FUNC_CODE));
    Check(EGifPutExtensionBlock(gif_.get(), 11, kApplication));
    Check(EGifPutExtensionBlock(gif_.get(), 3, kLoopForever));
    Check(EGifPutExtensionTrailer(gif_.get()));
  }

  void AddFrame(const Image& image) {
    if (image.width != width_ || image.height != height_) {
      Fail("frame is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
           ", the GIF is " + std::to_string(width_) + " x " + std::to_string(height_));
    }
    const bool first = frames_ == 0;
    Rect rect = first ? Rect{0, 0, width_, height_}
                      : ChangedRect(previous_, image.pixels, width_, height_);
    if (rect.width == 0) rect = Rect{0, 0, 1, 1};  // nothing changed: one clear pixel

    GraphicsControlBlock control;
    control.DisposalMode = DISPOSE_DO_NOT;
    control.UserInputFlag = false;
    control.DelayTime = delay_cs_;
    control.TransparentColor = kTransparentIndex;
    GifByteType extension[4];
    const auto length = static_cast<int>(EGifGCBToExtension(&control, extension));
    Check(EGifPutExtension(gif_.get(), GRAPHICS_EXT_FUNC_CODE, length, extension));
    Check(EGifPutImageDesc(gif_.get(), rect.left, rect.top, rect.width, rect.height, false, nullptr));

    const GifPalette& palette = FigurePalette();
    line_.resize(rect.width);
    for (int y = rect.top; y < rect.top + rect.height; ++y) {
      const std::size_t offset = (static_cast<std::size_t>(y) * width_ + rect.left) * 4;
      const std::uint8_t* p = image.pixels.data() + offset;
      const std::uint8_t* q = first ? nullptr : previous_.data() + offset;
      for (int x = 0; x < rect.width; ++x, p += 4) {
        const bool same = q != nullptr && std::memcmp(p, q + x * 4, 4) == 0;
        line_[x] = same ? kTransparentIndex : palette.IndexOf(p[0], p[1], p[2]);
      }
      Check(EGifPutLine(gif_.get(), line_.data(), rect.width));
    }
    previous_ = image.pixels;
    ++frames_;
  }

  void Finish() {
    if (frames_ == 0) Fail("no frames were added");
    int error = 0;
    const int status = EGifCloseFile(gif_.release(), &error);
    if (status != GIF_OK) Fail(GifErrorString(error));
    try {
      output_.Commit();
    } catch (const std::runtime_error& e) {
      throw RenderError(e.what());
    }
  }

 private:
  void Check(int status) {
    if (status != GIF_OK) Fail(GifErrorString(gif_->Error));
  }

  [[noreturn]] void Fail(const char* reason) { Fail(std::string(reason ? reason : "giflib error")); }
  [[noreturn]] void Fail(const std::string& reason) {
    throw RenderError("cannot write GIF " + output_.path() + ": " + reason);
  }

  AtomicFile output_;  // declared first: destroyed after gif_ is closed
  std::unique_ptr<GifFileType, GifCloser> gif_;
  int width_;
  int height_;
  int delay_cs_;
  int frames_ = 0;
  std::vector<std::uint8_t> previous_;
  std::vector<GifPixelType> line_;
};

GifWriter::GifWriter(const std::string& path, int width, int height, int delay_cs) {
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535 || delay_cs < 0 ||
      delay_cs > 65535) {
    throw RenderError("cannot write GIF " + path + ": bad size or frame delay");
  }
  try {
    impl_ = std::make_unique<Impl>(path, width, height, delay_cs);
  } catch (const RenderError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw RenderError(e.what());  // the temporary file could not be made
  }
}

GifWriter::~GifWriter() = default;

void GifWriter::AddFrame(const Image& image) {
  if (impl_ == nullptr) throw RenderError("GifWriter::AddFrame after Finish");
  impl_->AddFrame(image);
}

void GifWriter::Finish() {
  if (impl_ == nullptr) throw RenderError("GifWriter::Finish called twice");
  impl_->Finish();
  impl_.reset();
}

}  // namespace dynav
