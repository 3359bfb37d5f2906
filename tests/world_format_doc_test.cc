// docs/WORLD_FORMAT.md against the loader: the keys of every table of the
// page are the keys the loader allows (src/world/world_keys.h and the planner
// registrations), both ways, and every table renders (a header row and its
// separator, no row cut off by a blank line).
#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dynav/planner_registry.h"
#include "world/world_keys.h"

namespace dynav {
namespace {

using Rows = std::vector<std::vector<std::string>>;  // cells, trimmed

struct Section {
  std::string heading;       // "Top level", "`robot`"
  std::vector<Rows> tables;  // header row first, separator dropped
  std::vector<std::string> problems;
};

std::string Trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(' ');
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(' ') - begin + 1);
}

// "| a | b \| c |" -> {"a", "b \| c"}: cells split at unescaped bars.
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      cells.push_back(Trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

std::vector<Section> ReadSections(const std::string& path) {
  std::ifstream in(path);
  std::vector<Section> sections(1);
  std::vector<std::string> block;  // consecutive table lines
  auto end_block = [&](int line_number) {
    if (block.empty()) return;
    Section& section = sections.back();
    const bool separated = block.size() >= 2 && block[1].rfind("|---", 0) == 0;
    if (!separated)
      section.problems.push_back("the table ending before line " + std::to_string(line_number) +
                                 " has no header and separator: a blank line cut it from its table?");
    Rows rows;
    for (size_t i = 0; i < block.size(); ++i)
      if (i != 1 || !separated) rows.push_back(Cells(block[i]));
    section.tables.push_back(rows);
    block.clear();
  };
  int number = 0;
  bool fenced = false;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    if (fenced) continue;
    if (line.rfind("|", 0) == 0) {
      block.push_back(line);
      continue;
    }
    end_block(number);
    if (line.rfind("## ", 0) == 0) sections.push_back({line.substr(3), {}, {}});
  }
  end_block(number + 1);
  return sections;
}

// The `key` cells of a key table's first column, in order; rows such as
// "*planner name*" name no key.
std::vector<std::string> KeysOf(const Rows& table) {
  std::vector<std::string> keys;
  for (size_t i = 1; i < table.size(); ++i) {
    const std::string& first = table[i].empty() ? "" : table[i][0];
    if (first.size() > 2 && first.front() == '`' && first.back() == '`')
      keys.push_back(first.substr(1, first.size() - 2));
  }
  return keys;
}

// The built-in planner types, as the `type` row names them.
const std::vector<std::string> kBuiltInTypes = {"astar", "astar-apf", "predictive", "oracle"};

std::vector<std::string> PlannerKeys() {
  std::vector<std::string> keys = kCommonPlannerKeys;
  for (const std::string& type : kBuiltInTypes) {
    const PlannerRegistration* registration = FindPlannerType(type);
    if (registration == nullptr) continue;
    for (const std::string& key : ParamKeys(*registration))
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  return keys;
}

std::vector<std::string> Sorted(std::vector<std::string> keys) {
  std::sort(keys.begin(), keys.end());
  return keys;
}

const std::string kPage = std::string(DYNAV_SOURCE_DIR) + "/docs/WORLD_FORMAT.md";

TEST(WorldFormatDoc, EveryTableRenders) {
  const std::vector<Section> sections = ReadSections(kPage);
  ASSERT_GT(sections.size(), 5u) << "cannot read " << kPage;
  for (const Section& section : sections)
    for (const std::string& problem : section.problems) ADD_FAILURE() << section.heading << ": " << problem;
}

// Each map of a world file: the page's key tables, section by section, and
// the loader's lists.
TEST(WorldFormatDoc, KeyTablesAreTheLoadersKeys) {
  const std::map<std::string, std::vector<std::vector<std::string>>> expected = {
      {"Top level", {kTopLevelKeys}},
      {"`arena`", {kArenaKeys}},
      {"`robot`", {kRobotKeys, kSensorKeys, kSensorNoiseKeys}},
      {"`obstacles`", {kObstaclesKeys, kListedObstacleKeys}},
      {"`obstacles.crowd`", {kCrowdKeys, kAgentKeys, kCrowdOrcaKeys, kCrowdSocialForceKeys}},
      {"`physics`", {kPhysicsKeys}},
      {"`planners`", {PlannerKeys()}},
      {"`reference`", {kReferenceKeys, kReferenceRowKeys}},
  };
  std::set<std::string> seen;
  for (const Section& section : ReadSections(kPage)) {
    std::vector<std::vector<std::string>> tables;
    for (const Rows& table : section.tables)
      if (!table.empty() && !table[0].empty() && table[0][0] == "Key") tables.push_back(KeysOf(table));
    if (tables.empty()) continue;
    SCOPED_TRACE(section.heading);
    const auto want = expected.find(section.heading);
    ASSERT_NE(want, expected.end()) << "a key table in a section the loader has no keys for";
    seen.insert(section.heading);
    ASSERT_EQ(tables.size(), want->second.size());
    for (size_t i = 0; i < tables.size(); ++i) EXPECT_EQ(Sorted(tables[i]), Sorted(want->second[i])) << "table " << i;
  }
  EXPECT_EQ(seen.size(), expected.size()) << "a map of the world file has no key table on the page";
}

TEST(WorldFormatDoc, TypeRowNamesEveryBuiltInType) {
  for (const std::string& type : kBuiltInTypes) EXPECT_NE(FindPlannerType(type), nullptr) << type;
  for (const Section& section : ReadSections(kPage)) {
    if (section.heading != "`planners`") continue;
    for (const Rows& table : section.tables)
      for (const std::vector<std::string>& row : table)
        if (row.size() > 1 && row[0] == "`type`")
          for (const std::string& type : kBuiltInTypes)
            EXPECT_NE(row[1].find("`" + type + "`"), std::string::npos) << type;
    return;
  }
  ADD_FAILURE() << "no `planners` section";
}

TEST(WorldFormatDoc, ReferenceTableListsThePapersTables) {
  for (const Section& section : ReadSections(kPage)) {
    if (section.heading != "`reference`") continue;
    ASSERT_FALSE(section.tables.empty());
    for (const std::vector<std::string>& row : section.tables[0])
      if (row.size() > 1 && row[0] == "`table`")
        for (const std::string& table : kPaperTables) EXPECT_NE(row[1].find("`" + table + "`"), std::string::npos);
    return;
  }
  ADD_FAILURE() << "no `reference` section";
}

}  // namespace
}  // namespace dynav
