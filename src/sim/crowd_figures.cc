#include "sim/crowd_figures.h"

#include <algorithm>
#include <vector>

#include "base/number_format.h"
#include "sim/obstacle_course.h"

namespace dynav {

CrowdFigures MeasureCrowd(const WorldDef& world, int run_index) {
  WorldDef alone = world;
  alone.obstacles.crowd.sees_robot = false;  // the robot is not there
  ObstacleCourse course(alone, run_index);
  const int substeps = course.substeps();
  std::vector<ObstacleState> states;
  int boundary = 0;
  while (!course.crowd()->AllArrived() && boundary < world.max_ticks * substeps) {
    course.StatesAt(++boundary, &states);
    course.ForgetBefore(boundary);
  }
  const CrowdStats& stats = course.crowd()->stats();
  CrowdFigures f;
  f.agents = static_cast<int>(stats.arrival_boundary.size());
  f.ticks = (boundary + substeps - 1) / substeps;
  double length = 0.0;
  int last = 0;
  for (size_t i = 0; i < stats.arrival_boundary.size(); ++i) {
    if (stats.arrival_boundary[i] < 0) continue;
    ++f.arrived;
    length += stats.path_length[i];
    last = std::max(last, stats.arrival_boundary[i]);
  }
  if (f.arrived == f.agents) f.completion_time = static_cast<double>(last) / substeps;
  f.mean_path_length = f.arrived > 0 ? length / f.arrived : 0.0;
  f.min_separation = stats.min_separation;
  return f;
}

std::string FormatCrowdFigures(int run_index, const CrowdFigures& f) {
  std::string text = "crowd run " + std::to_string(run_index) + ": " + std::to_string(f.arrived) + " of " +
                     std::to_string(f.agents) + " agents arrived";
  text += f.completion_time >= 0.0 ? ", completion time " + FormatSignificant(f.completion_time, 6) + " ticks"
                                   : " within max_ticks " + std::to_string(f.ticks);
  text += ", mean path length " + FormatSignificant(f.mean_path_length, 6) + ", smallest separation " +
          FormatSignificant(f.min_separation, 4) + "\n";
  return text;
}

}  // namespace dynav
