// trace.csv (SPEC section 5): every body at the start of each tick and at the
// end of every substep.
#pragma once

#include <string>
#include <vector>

#include "dynav/batch.h"
#include "dynav/simulation.h"

namespace dynav {

inline constexpr const char* kTraceCsvHeader = "planner,run,tick,substep,kind,id,x,y,vx,vy,radius\n";

// Appends the rows of each tick of one run to a string.
class TraceCsvWriter : public RunObserver {
 public:
  TraceCsvWriter(const std::string& planner, int run) : row_start_(planner + "," + std::to_string(run)) {}
  void OnTick(const TickView& view) override;
  std::string& text() { return text_; }

 private:
  std::string row_start_;  // "planner,run"
  std::string text_;
};

// BatchOptions::observer for trace.csv: a TraceCsvWriter for every run.
RunObserverFactory TraceCsvObservers();

// trace.csv of a batch run with TraceCsvObservers(): the header, then each
// run's rows in the order of result.records.
std::string TraceCsvText(const BatchResult& result);

// Joins two trace.csv texts (each with the header, rows grouped by run) into
// one, runs ordered by (position of the planner in planner_order, run).
std::string MergeTraceCsv(const std::string& first, const std::string& second,
                          const std::vector<std::string>& planner_order);

}  // namespace dynav
