#include "dynav/run_record.h"

namespace dynav {

const char* OutcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kReached: return "reached";
    case Outcome::kCrashed: return "crashed";
    case Outcome::kTimeout: return "timeout";
  }
  return "unknown";
}

bool ParseOutcome(const std::string& name, Outcome* outcome) {
  for (Outcome o : {Outcome::kReached, Outcome::kCrashed, Outcome::kTimeout}) {
    if (name == OutcomeName(o)) {
      *outcome = o;
      return true;
    }
  }
  return false;
}

}  // namespace dynav
