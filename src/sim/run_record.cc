// Outcome names and counters (include/dynav/run_record.h): in sim, which produces the
// records, so that frames and reports above it can name outcomes.
#include "dynav/run_record.h"

#include <cassert>

namespace dynav {

const char* OutcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kReached:
      return "reached";
    case Outcome::kCrashed:
      return "crashed";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kInvalid:
      return "invalid";
  }
  return "timeout";  // unreachable; keeps -Wreturn-type quiet
}

bool ParseOutcome(const std::string& name, Outcome* outcome) {
  for (Outcome candidate : {Outcome::kReached, Outcome::kCrashed, Outcome::kTimeout, Outcome::kInvalid}) {
    if (name == OutcomeName(candidate)) {
      *outcome = candidate;
      return true;
    }
  }
  return false;
}

bool IsFailure(Outcome outcome) { return outcome == Outcome::kCrashed || outcome == Outcome::kInvalid; }

long long CounterValue(const RunRecord& record, const std::string& name) {
  for (const auto& [counter, value] : record.counters)
    if (counter == name) return value;
  return 0;
}

double MotionValue(const RunRecord& record, const std::string& name) {
  assert(IsMotionColumn(name));
  return name == kRunsCsvMotionColumns[0] ? record.mean_abs_jerk : record.angular_effort;
}

}  // namespace dynav
