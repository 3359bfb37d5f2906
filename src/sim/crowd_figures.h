// What a crowd does by itself in one run, the robot aside: the figures the
// ORCA paper and RVO2 report for a scenario (when every agent has arrived,
// how far they walked, how close two came), printed by `dynav run`.
#pragma once

#include <string>

#include "dynav/world_def.h"

namespace dynav {

struct CrowdFigures {
  int agents = 0;
  int arrived = 0;              // agents that reached their first goal
  double completion_time = -1;  // ticks until the last arrival; -1 unless all arrived
  double mean_path_length = 0;  // units, over the arrived agents, each to its arrival
  double min_separation = 0;    // smallest surface distance of two agents (negative: overlap)
  int ticks = 0;                // ticks simulated: to the last arrival, or max_ticks
};

// Steps run run_index's crowd alone (obstacles.crowd.sees_robot false: the
// robot is not there) until every agent has arrived or max_ticks.
CrowdFigures MeasureCrowd(const WorldDef& world, int run_index);

// "crowd run 0: 250 of 250 agents arrived, completion time 412.25 ticks, ..."
std::string FormatCrowdFigures(int run_index, const CrowdFigures& figures);

}  // namespace dynav
