// Labels drawn with FreeType straight into an Image (after the GL read-back),
// with integer pen positions and integer blending, so text is deterministic.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dynav/render.h"

namespace dynav {

inline constexpr char kLabelFontPath[] = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class TextDrawer {
 public:
  // Loads the font at pixel height px; throws RenderError when it cannot.
  TextDrawer(const std::string& font_path, int px);
  ~TextDrawer();
  TextDrawer(const TextDrawer&) = delete;
  TextDrawer& operator=(const TextDrawer&) = delete;

  // Recommended distance between baselines and the height above the baseline.
  int line_height() const { return line_height_; }
  int ascender() const { return ascender_; }

  // Width in pixels of text (UTF-8) as Draw would set it.
  int Measure(const std::string& text);

  // Draws text (UTF-8) with its baseline at row `baseline`, starting at
  // column x; returns the column after the last glyph. Clipped to the image.
  int Draw(const std::string& text, int x, int baseline, Rgba colour, Image* image);

 private:
  struct Glyph {
    int left = 0;     // bitmap offset from the pen
    int top = 0;      // bitmap rows above the baseline
    int advance = 0;  // pixels
    int width = 0;
    int rows = 0;
    std::vector<std::uint8_t> coverage;  // width * rows
  };
  const Glyph& GlyphFor(char32_t code);

  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  int line_height_ = 0;
  int ascender_ = 0;
  std::map<char32_t, Glyph> glyphs_;
};

}  // namespace dynav
