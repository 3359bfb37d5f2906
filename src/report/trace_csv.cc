#include "report/trace_csv.h"

#include <cstdio>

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

}  // namespace dynav
