// Reads what `dynav run` writes (runs.csv, trace.csv) back into tests.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace dynav::testing {

inline std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream fields_in(line);
    for (std::string f; std::getline(fields_in, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

struct TraceBody {
  double x, y, radius;
};
// (planner, run) -> tick -> substep -> bodies (robot at index 0).
using Trace = std::map<std::pair<std::string, int>, std::map<int, std::map<int, std::vector<TraceBody>>>>;

inline Trace ParseTrace(const std::string& text) {
  const auto rows = ParseCsv(text);
  EXPECT_EQ(rows.at(0).size(), 11u);
  Trace trace;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    auto& bodies = trace[{r[0], std::stoi(r[1])}][std::stoi(r[2])][std::stoi(r[3])];
    const TraceBody body{std::stod(r[6]), std::stod(r[7]), std::stod(r[10])};
    if (r[4] == "robot") bodies.insert(bodies.begin(), body);
    else bodies.push_back(body);
  }
  return trace;
}

}  // namespace dynav::testing
