// Reading MovingAI `.scen` scenario files (version 1).
#include <string>
#include <string_view>
#include <vector>

#include "base/text_input.h"
#include "dynav/input_error.h"
#include "dynav/movingai.h"

namespace dynav {
namespace {

constexpr int kFieldCount = 9;
constexpr const char* kFieldNames[kFieldCount] = {
    "bucket", "map", "map width", "map height", "start x", "start y", "goal x", "goal y", "optimal length"};

struct Field {
  std::string_view text;
  int column;  // 1-based
};

std::vector<Field> SplitTabs(const std::string& line) {
  std::vector<Field> fields;
  size_t begin = 0;
  for (;;) {
    const size_t end = line.find('\t', begin);
    const size_t stop = end == std::string::npos ? line.size() : end;
    fields.push_back({std::string_view(line).substr(begin, stop - begin), static_cast<int>(begin) + 1});
    if (end == std::string::npos) return fields;
    begin = end + 1;
  }
}

class ScenarioParser {
 public:
  ScenarioParser(const std::string& source, const MovingAiMap& map) : source_(source), map_(map) {}

  std::vector<MovingAiInstance> Parse(const std::string& text) {
    const std::vector<std::string> lines = SplitLines(text);
    if (lines.empty()) Fail(1, 0, "empty scenario file; expected 'version 1'");
    if (lines[0] != "version 1" && lines[0] != "version 1.0")
      Fail(1, 1, "expected 'version 1', got '" + lines[0] + "'");
    std::vector<MovingAiInstance> instances;
    for (size_t i = 1; i < lines.size(); ++i) {
      if (IsBlank(lines[i])) continue;
      instances.push_back(ParseInstance(lines[i], static_cast<int>(i) + 1));
    }
    return instances;
  }

 private:
  [[noreturn]] void Fail(int line, int column, const std::string& message) const {
    throw InputError(source_, line, column, message);
  }

  int Int(const Field& f, int index, int line) const {
    int value = 0;
    if (!ParseInt(f.text, &value) || value < 0)
      Fail(line, f.column, std::string(kFieldNames[index]) + " must be a non-negative integer, got '" +
                               std::string(f.text) + "'");
    return value;
  }

  // A start or goal: inside the map and passable.
  Cell Endpoint(const std::vector<Field>& fields, int x_index, int line) const {
    const Cell c{Int(fields[x_index], x_index, line), Int(fields[x_index + 1], x_index + 1, line)};
    const std::string what = x_index == 4 ? "start" : "goal";
    const std::string at = " (" + std::to_string(c.x) + "," + std::to_string(c.y) + ")";
    if (!map_.Contains(c)) Fail(line, fields[x_index].column, what + at + " is outside the map");
    if (map_.IsBlockedInFile(c)) Fail(line, fields[x_index].column, what + at + " is a blocked cell");
    return c;
  }

  MovingAiInstance ParseInstance(const std::string& text, int line) const {
    const std::vector<Field> fields = SplitTabs(text);
    if (fields.size() != kFieldCount)
      Fail(line, 0, "expected 9 tab-separated fields (bucket, map, width, height, start x, start y, "
                    "goal x, goal y, optimal length), got " + std::to_string(fields.size()));
    MovingAiInstance instance;
    instance.line = line;
    instance.bucket = Int(fields[0], 0, line);
    instance.map_name = std::string(fields[1].text);
    if (Int(fields[2], 2, line) != map_.width || Int(fields[3], 3, line) != map_.height)
      Fail(line, fields[2].column, "map size " + std::string(fields[2].text) + " x " +
                                       std::string(fields[3].text) + " differs from the map's " +
                                       std::to_string(map_.width) + " x " + std::to_string(map_.height));
    instance.start = Endpoint(fields, 4, line);
    instance.goal = Endpoint(fields, 6, line);
    if (!ParseDouble(fields[8].text, &instance.optimal) || instance.optimal < 0.0)
      Fail(line, fields[8].column, "optimal length must be a non-negative number, got '" +
                                       std::string(fields[8].text) + "'");
    return instance;
  }

  std::string source_;
  const MovingAiMap& map_;
};

}  // namespace

std::vector<MovingAiInstance> ParseMovingAiScenario(const std::string& text,
                                                    const std::string& source_name,
                                                    const MovingAiMap& map) {
  return ScenarioParser(source_name, map).Parse(text);
}

std::vector<MovingAiInstance> LoadMovingAiScenario(const std::string& path, const MovingAiMap& map) {
  return ParseMovingAiScenario(ReadTextFile(path, "scenario file", kMaxMovingAiFileBytes), path, map);
}

}  // namespace dynav
