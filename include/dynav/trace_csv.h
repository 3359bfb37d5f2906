// trace.csv (SPEC section 5): every body at the start of each tick and at the
// end of every substep.
#pragma once

#include <string>
#include <vector>

#include "dynav/batch.h"
#include "dynav/simulation.h"

namespace dynav {

inline constexpr const char* kTraceCsvHeader = "planner,run,tick,substep,kind,id,x,y,vx,vy,radius\n";
// The header when the robot is continuous (TickView::robot_heading): the
// robot's rows end with its heading in radians from +x, the obstacles' with
// an empty field. Grid robots' traces keep kTraceCsvHeader.
inline constexpr const char* kTraceCsvHeadingHeader = "planner,run,tick,substep,kind,id,x,y,vx,vy,radius,heading\n";

// Appends the rows of each tick of one run to a string.
class TraceCsvWriter : public RunObserver {
 public:
  TraceCsvWriter(const std::string& planner, int run) : row_start_(planner + "," + std::to_string(run)) {}
  void OnTick(const TickView& view) override;
  std::string& text() { return text_; }
  // Whether its rows carry the heading column (a continuous robot's run).
  bool heading() const { return heading_; }

 private:
  std::string row_start_;  // "planner,run"
  std::string text_;
  bool heading_ = false;
};

// BatchOptions::observer for trace.csv: a TraceCsvWriter for every run.
RunObserverFactory TraceCsvObservers();

// trace.csv of a batch run with TraceCsvObservers(): the header (with the
// heading column when any run's robot is continuous), then each run's rows
// in the order of result.records.
std::string TraceCsvText(const BatchResult& result);

// Joins two trace.csv texts (each with the header, rows grouped by run) into
// one, runs ordered by (position of the planner in planner_order, run); the
// header is kTraceCsvHeadingHeader when either text has it (both are of one
// world; a text without rows may have the plain one).
std::string MergeTraceCsv(const std::string& first, const std::string& second,
                          const std::vector<std::string>& planner_order);

}  // namespace dynav
