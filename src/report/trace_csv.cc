#include "dynav/trace_csv.h"

#include <algorithm>
#include <map>
#include <memory>
#include <sstream>

#include "base/number_format.h"

namespace dynav {

void TraceCsvWriter::OnTick(const TickView& view) {
  heading_ = heading_ || view.robot_heading;
  const std::string tick = "," + std::to_string(view.tick) + ",";
  for (const BodySample& b : *view.samples) {
    text_ += row_start_;
    text_ += tick;
    text_ += std::to_string(b.substep);
    text_ += b.is_robot ? ",robot," : ",obstacle,";
    text_ += std::to_string(b.id);
    for (double x : {b.position.x(), b.position.y(), b.velocity.x(), b.velocity.y(), b.radius}) {
      text_ += ',';
      AppendG10(x, &text_);
    }
    if (view.robot_heading) {
      text_ += ',';
      if (b.is_robot) AppendG10(b.heading, &text_);
    }
    text_ += '\n';
  }
}

RunObserverFactory TraceCsvObservers() {
  return [](const PlannerDef& planner, int run) { return std::make_unique<TraceCsvWriter>(planner.name, run); };
}

std::string TraceCsvText(const BatchResult& result) {
  std::string rows;
  bool heading = false;
  for (const std::unique_ptr<RunObserver>& observer : result.observers)
    if (auto* trace = dynamic_cast<TraceCsvWriter*>(observer.get())) {
      rows += trace->text();
      heading = heading || trace->heading();
    }
  return (heading ? kTraceCsvHeadingHeader : kTraceCsvHeader) + rows;
}

std::string MergeTraceCsv(const std::string& first, const std::string& second,
                          const std::vector<std::string>& planner_order) {
  // Rows of each run, keyed by (planner position, run).
  std::map<std::pair<long, int>, std::string> runs;
  // A batch that ran nothing new writes the plain header; the heading one
  // of either text wins.
  std::string header = kTraceCsvHeader;
  for (const std::string* text : {&first, &second})
    if (text->rfind(kTraceCsvHeadingHeader, 0) == 0) header = kTraceCsvHeadingHeader;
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
  std::string merged = header;
  for (const auto& [key, rows] : runs) merged += rows;
  return merged;
}

}  // namespace dynav
