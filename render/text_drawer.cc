#include "text_drawer.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

namespace dynav {
namespace {

// Decodes UTF-8; a malformed byte stands for itself (Latin-1), so any label
// draws something.
std::u32string DecodeUtf8(const std::string& text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char lead = text[i];
    int extra = lead >= 0xF0 ? 3 : lead >= 0xE0 ? 2 : lead >= 0xC0 ? 1 : 0;
    char32_t code = extra == 0 ? lead : lead & (0x3F >> extra);
    bool valid = i + extra < text.size();
    for (int k = 1; valid && k <= extra; ++k) {
      const unsigned char next = text[i + k];
      valid = (next & 0xC0) == 0x80;
      code = (code << 6) | (next & 0x3F);
    }
    if (!valid) {
      code = lead;
      extra = 0;
    }
    out.push_back(code);
    i += extra + 1;
  }
  return out;
}

std::uint8_t Mix(int over, int under, int coverage) {
  return static_cast<std::uint8_t>((over * coverage + under * (255 - coverage) + 127) / 255);
}

}  // namespace

TextDrawer::TextDrawer(const std::string& font_path, int px) {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw RenderError("cannot initialise FreeType");
  library_ = library;
  FT_Face face = nullptr;
  if (FT_New_Face(library, font_path.c_str(), 0, &face) != 0) {
    FT_Done_FreeType(library);
    throw RenderError("cannot load the label font " + font_path +
                      " (install fonts-dejavu-core)");
  }
  face_ = face;
  FT_Set_Pixel_Sizes(face, 0, px);
  ascender_ = static_cast<int>((face->size->metrics.ascender + 63) >> 6);
  line_height_ = static_cast<int>((face->size->metrics.height + 63) >> 6);
}

TextDrawer::~TextDrawer() {
  FT_Done_Face(static_cast<FT_Face>(face_));
  FT_Done_FreeType(static_cast<FT_Library>(library_));
}

const TextDrawer::Glyph& TextDrawer::GlyphFor(char32_t code) {
  auto found = glyphs_.find(code);
  if (found != glyphs_.end()) return found->second;
  Glyph glyph;
  FT_Face face = static_cast<FT_Face>(face_);
  if (FT_Load_Char(face, code, FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bitmap = slot->bitmap;
    glyph.left = slot->bitmap_left;
    glyph.top = slot->bitmap_top;
    glyph.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    glyph.width = static_cast<int>(bitmap.width);
    glyph.rows = static_cast<int>(bitmap.rows);
    glyph.coverage.resize(static_cast<std::size_t>(glyph.width) * glyph.rows);
    for (int row = 0; row < glyph.rows; ++row) {
      std::copy_n(bitmap.buffer + row * bitmap.pitch, glyph.width,
                  glyph.coverage.begin() + row * glyph.width);
    }
  }
  return glyphs_.emplace(code, std::move(glyph)).first->second;
}

int TextDrawer::Measure(const std::string& text) {
  int width = 0;
  for (char32_t code : DecodeUtf8(text)) width += GlyphFor(code).advance;
  return width;
}

int TextDrawer::Draw(const std::string& text, int x, int baseline, Rgba colour, Image* image) {
  for (char32_t code : DecodeUtf8(text)) {
    const Glyph& glyph = GlyphFor(code);
    for (int row = 0; row < glyph.rows; ++row) {
      const int y = baseline - glyph.top + row;
      if (y < 0 || y >= image->height) continue;
      for (int column = 0; column < glyph.width; ++column) {
        const int px = x + glyph.left + column;
        const int coverage = glyph.coverage[row * glyph.width + column];
        if (px < 0 || px >= image->width || coverage == 0) continue;
        std::uint8_t* p = &image->pixels[(static_cast<std::size_t>(y) * image->width + px) * 4];
        p[0] = Mix(colour.r, p[0], coverage);
        p[1] = Mix(colour.g, p[1], coverage);
        p[2] = Mix(colour.b, p[2], coverage);
      }
    }
    x += glyph.advance;
  }
  return x;
}

}  // namespace dynav
