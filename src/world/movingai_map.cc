// Reading MovingAI `.map` files.
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "base/text_input.h"
#include "dynav/input_error.h"
#include "dynav/movingai.h"

namespace dynav {
namespace {

// 0 passable, 1 blocked, -1 not a map character. Water (W) is blocked: the
// robot cannot cross it.
int Terrain(char c) {
  switch (c) {
    case '.': case 'G': case 'S': return 0;
    case '@': case 'O': case 'T': case 'W': return 1;
    default: return -1;
  }
}

std::vector<std::string> Words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

class MapParser {
 public:
  MapParser(const std::string& text, const std::string& source)
      : lines_(SplitLines(text)), source_(source) {}

  MovingAiMap Parse() {
    if (lines_.empty() || (lines_.size() == 1 && IsBlank(lines_[0])))
      Fail(1, 0, "empty map file; expected 'type octile'");
    ExpectWords(1, {"type", "octile"});
    ReadSizes();
    ExpectWords(4, {"map"});
    ReadRows();
    return std::move(map_);
  }

 private:
  [[noreturn]] void Fail(int line, int column, const std::string& message) const {
    throw InputError(source_, line, column, message);
  }

  const std::string& Line(int line, const std::string& expected) const {
    if (line > static_cast<int>(lines_.size()))
      Fail(line, 0, "unexpected end of file; expected " + expected);
    return lines_[line - 1];
  }

  void ExpectWords(int line, const std::vector<std::string>& words) {
    std::string expected;
    for (const std::string& w : words) expected += (expected.empty() ? "" : " ") + w;
    if (Words(Line(line, "'" + expected + "'")) != words)
      Fail(line, 1, "expected '" + expected + "', got '" + lines_[line - 1] + "'");
  }

  // Lines 2 and 3: "height H" and "width W", in either order.
  void ReadSizes() {
    for (int line = 2; line <= 3; ++line) {
      const std::string& text = Line(line, "'height H' and 'width W'");
      const std::vector<std::string> words = Words(text);
      int* size = nullptr;
      if (words.size() == 2 && words[0] == "height" && map_.height == 0) size = &map_.height;
      if (words.size() == 2 && words[0] == "width" && map_.width == 0) size = &map_.width;
      if (size == nullptr)
        Fail(line, 1, std::string("expected '") + (map_.height == 0 ? "height H" : "width W") +
                          "', got '" + text + "'");
      if (!ParseInt(words[1], size) || *size < 1 || *size > kMaxMovingAiSide)
        Fail(line, static_cast<int>(text.find(words[1])) + 1,
             words[0] + " must be an integer in [1, " + std::to_string(kMaxMovingAiSide) +
                 "], got '" + words[1] + "'");
    }
  }

  void ReadRows() {
    const int w = map_.width;
    const int h = map_.height;
    map_.file_blocked.assign(static_cast<size_t>(w) * h, 0);
    map_.arena_blocked.assign(static_cast<size_t>(w) * h, 0);
    constexpr int kFirstRowLine = 5;
    for (int row = 0; row < h; ++row) {
      const int line = kFirstRowLine + row;
      if (line > static_cast<int>(lines_.size()))
        Fail(line, 0, "missing map rows: expected " + std::to_string(h) + ", found " +
                          std::to_string(row));
      const std::string& text = lines_[line - 1];
      const int length = static_cast<int>(text.size());
      if (length != w)
        Fail(line, std::min(length, w) + 1,
             std::string("map row is too ") + (length < w ? "short" : "long") + ": " +
                 std::to_string(length) + " characters, expected " + std::to_string(w));
      for (int x = 0; x < w; ++x) {
        const int terrain = Terrain(text[x]);
        if (terrain < 0)
          Fail(line, x + 1, std::string("unknown map character '") + text[x] +
                                "' (expected one of . G S @ O T W)");
        map_.file_blocked[static_cast<size_t>(row) * w + x] = static_cast<std::uint8_t>(terrain);
        map_.arena_blocked[static_cast<size_t>(h - 1 - row) * w + x] = static_cast<std::uint8_t>(terrain);
      }
    }
    for (int line = kFirstRowLine + h; line <= static_cast<int>(lines_.size()); ++line)
      if (!IsBlank(lines_[line - 1]))
        Fail(line, 1, "unexpected text after the " + std::to_string(h) + " map rows");
  }

  std::vector<std::string> lines_;
  std::string source_;
  MovingAiMap map_;
};

}  // namespace

MovingAiMap ParseMovingAiMap(const std::string& text, const std::string& source_name) {
  return MapParser(text, source_name).Parse();
}

MovingAiMap LoadMovingAiMap(const std::string& path) {
  return ParseMovingAiMap(ReadTextFile(path, "map file", kMaxMovingAiFileBytes), path);
}

}  // namespace dynav
