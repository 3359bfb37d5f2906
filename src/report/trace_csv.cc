#include "report/trace_csv.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace dynav {

void TraceCsvWriter::OnTick(const TickView& view) {
  char line[320];
  for (const BodySample& b : *view.samples) {
    const int n = std::snprintf(line, sizeof line, "%s,%d,%d,%d,%s,%d,%.10g,%.10g,%.10g,%.10g,%.10g\n",
                                planner_.c_str(), run_, view.tick, b.substep,
                                b.is_robot ? "robot" : "obstacle", b.id, b.position.x(),
                                b.position.y(), b.velocity.x(), b.velocity.y(), b.radius);
    text_.append(line, static_cast<size_t>(n));
  }
}

std::string MergeTraceCsv(const std::string& first, const std::string& second,
                          const std::vector<std::string>& planner_order) {
  // Rows of each run, keyed by (planner position, run).
  std::map<std::pair<long, int>, std::string> runs;
  for (const std::string* text : {&first, &second}) {
    std::istringstream in(*text);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      const size_t comma = line.find(',');
      const std::string planner = line.substr(0, comma);
      const long position = std::find(planner_order.begin(), planner_order.end(), planner) - planner_order.begin();
      const int run = std::atoi(line.c_str() + comma + 1);
      runs[{position, run}] += line + "\n";
    }
  }
  std::string merged = kTraceCsvHeader;
  for (const auto& [key, rows] : runs) merged += rows;
  return merged;
}

}  // namespace dynav
