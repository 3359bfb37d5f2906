// WritePng: libpng at zlib level 1 with no row filters (about 4x faster than
// the defaults on an 800 x 800 frame, files about 1.5x larger).
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <string>
#include <vector>

#include "dynav/atomic_file.h"
#include "dynav/render.h"

namespace dynav {
namespace {

// libpng reports errors by longjmp; this function owns no C++ objects with
// destructors, so the jump skips nothing. Returns false on a libpng error.
bool EncodePng(const Image& image, png_bytep* rows, std::FILE* file) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // the input has RGBA, drop the A
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw RenderError("cannot write " + path + ": the image is empty or malformed");
  }
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) {
    // libpng does not write through these pointers.
    rows[y] = const_cast<png_bytep>(&image.pixels[static_cast<std::size_t>(y) * image.width * 4]);
  }
  try {
    AtomicFile output(path);
    if (!EncodePng(image, rows.data(), output.file())) {
      throw RenderError("cannot write " + path + ": PNG encoding failed");
    }
    output.Commit();
  } catch (const RenderError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw RenderError(e.what());  // the file system's reason, naming the path
  }
}

}  // namespace dynav
