// Outcome names (include/dynav/run_record.h): in sim, which produces the
// records, so that frames and reports above it can name outcomes.
#include "dynav/run_record.h"

namespace dynav {

const char* OutcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kReached:
      return "reached";
    case Outcome::kCrashed:
      return "crashed";
    case Outcome::kTimeout:
      return "timeout";
  }
  return "timeout";  // unreachable; keeps -Wreturn-type quiet
}

bool ParseOutcome(const std::string& name, Outcome* outcome) {
  for (Outcome candidate : {Outcome::kReached, Outcome::kCrashed, Outcome::kTimeout}) {
    if (name == OutcomeName(candidate)) {
      *outcome = candidate;
      return true;
    }
  }
  return false;
}

}  // namespace dynav
