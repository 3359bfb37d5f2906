// Shared fixtures for the report tests: the paper's Table I as run records.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "dynav/run_record.h"
#include "dynav/world_def.h"
#include "plan/apf_planner.h"

namespace dynav::testing {

// One row of a paper-style table: iterations, distance, crashed.
struct PaperCell {
  int iterations;
  double distance;
  int crashed;
};

// Table I of the paper, runs 1..20, planner A then planner B.
inline const std::vector<PaperCell>& TableOneA() {
  static const std::vector<PaperCell> cells = {
      {75, 98.0244, 1},   {99, 137.1787, 0}, {69, 92.4386, 1},   {102, 139.3503, 0},
      {106, 141.6934, 0}, {32, 43.4264, 1},  {139, 160.6102, 0}, {14, 17.9706, 1},
      {24, 32.5269, 1},   {55, 75.5391, 1},  {99, 137.1787, 0},  {102, 139.3503, 0},
      {101, 138.7645, 0}, {67, 91.267, 1},   {60, 82.6102, 1},   {99, 137.1787, 0},
      {186, 188.5563, 0}, {62, 85.8528, 1},  {99, 137.1787, 0},  {42, 57.1543, 1}};
  return cells;
}

inline const std::vector<PaperCell>& TableOneB() {
  static const std::vector<PaperCell> cells = {
      {126, 165.8356, 0}, {99, 137.1787, 0},  {222, 296.2153, 0}, {139, 184.2203, 0},
      {106, 141.6934, 0}, {199, 247.9483, 0}, {115, 154.0071, 0}, {143, 192.3625, 0},
      {179, 218.4214, 0}, {126, 169.1493, 0}, {99, 137.1787, 0},  {102, 139.3503, 0},
      {105, 142.7645, 0}, {176, 217.4924, 0}, {82, 112.4802, 1},  {101, 139.5929, 0},
      {145, 197.6762, 0}, {145, 199.333, 0},  {105, 143.5929, 0}, {113, 156.1493, 0}};
  return cells;
}

inline RunRecord MakeRecord(const std::string& planner, int run, const PaperCell& cell) {
  RunRecord r;
  r.world = "table1";
  r.planner = planner;
  r.run = run;
  r.seed = 1000003ULL * static_cast<unsigned long long>(run + 1);
  r.outcome = cell.crashed ? Outcome::kCrashed : Outcome::kReached;
  r.crashed = cell.crashed;
  r.iterations = cell.iterations;
  r.moves = cell.iterations - (cell.crashed ? 1 : 2);
  r.ticks = r.moves + cell.crashed;
  r.distance = cell.distance;
  r.min_clearance = cell.crashed ? 0.0 : 0.25 + 0.01 * run;
  r.crash_time = cell.crashed ? r.moves + 0.375 : -1.0;
  r.hit = cell.crashed ? run % 3 : RunRecord::kHitNone;  // an obstacle id
  if (planner == "B") r.counters = {{"repulsion_ticks", run % 7}};
  r.plan_us_mean = 12.5 + run;
  r.plan_us_max = 40.0 + run;
  return r;
}

// r as a run that ended invalid after `moves` moves (docs/MODEL.md): the
// invalid tick counts in ticks and iterations, not in moves or distance.
inline RunRecord AsInvalid(RunRecord r, int moves) {
  r.outcome = Outcome::kInvalid;
  r.crashed = 0;
  r.moves = moves;
  r.ticks = moves + 1;
  r.iterations = moves + 1;
  r.distance = moves;
  r.crash_time = -1.0;
  r.hit = RunRecord::kHitNone;
  r.spl = 0.0;
  r.message = "planner '" + r.planner + "' at run " + std::to_string(r.run) + ", tick " + std::to_string(moves) +
              " commanded (5, 0), outside the robot's max_speed 1; the run ends invalid";
  return r;
}

// Both planners' 20 runs, A's first.
inline std::vector<RunRecord> TableOneRecords() {
  std::vector<RunRecord> records;
  for (int i = 0; i < 20; ++i) records.push_back(MakeRecord("A", i, TableOneA()[i]));
  for (int i = 0; i < 20; ++i) records.push_back(MakeRecord("B", i, TableOneB()[i]));
  return records;
}

// The world of Table I with the paper's published means and failure rates.
inline WorldDef TableOneWorld() {
  WorldDef world;
  world.name = "table1";
  world.planners.resize(2);
  world.planners[0].name = "A";
  world.planners[1].name = "B";
  world.planners[1].type = "astar-apf";
  world.reference.table = "I";
  world.reference.rows = {{"A", 81.6, 106.6925, 0.5, 20}, {"B", 131.35, 174.6321, 0.05, 20}};
  return world;
}

}  // namespace dynav::testing
