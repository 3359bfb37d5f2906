// dynav's AstarSearch against the Boost Graph Library's astar_search on all
// 1000 instances of MovingAI brc202d (530 x 481), same graph, same heuristic.
// Prints the time ratio after the benchmark table.
#include <benchmark/benchmark.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "dynav/astar.h"
#include "dynav/movingai.h"
#include "dynav/planning_grid.h"

namespace dynav {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

// The scenario in arena orientation, loaded once.
struct Scenario {
  MovingAiMap map;
  PlanningGrid grid;
  std::vector<MovingAiInstance> instances;  // start and goal in arena cells
};

const Scenario& Brc202d() {
  static const Scenario scenario = [] {
    Scenario s;
    const std::string root = DYNAV_SOURCE_DIR;
    s.map = LoadMovingAiMap(root + "/worlds/maps/brc202d.map");
    s.instances = LoadMovingAiScenario(root + "/tests/data/movingai/brc202d-random-1.scen", s.map);
    s.grid = PlanningGrid(s.map.width, s.map.height);
    s.grid.ResetToStatic(s.map.arena_blocked);
    for (MovingAiInstance& in : s.instances) {
      in.start = s.map.FileToArena(in.start);
      in.goal = s.map.FileToArena(in.goal);
    }
    return s;
  }();
  return scenario;
}

double Heuristic(Heuristic h, int dx, int dy) {
  const double ax = std::abs(dx), ay = std::abs(dy);
  if (h == Heuristic::kEuclidean) return std::sqrt(ax * ax + ay * ay);
  return std::max(ax, ay) + (kSqrt2 - 1.0) * std::min(ax, ay);
}

void ExpectOptimal(double length, double optimal, const char* who) {
  if (std::abs(length - optimal) > 1e-4 * std::max(optimal, 1.0)) {
    std::fprintf(stderr, "%s: length %.8f, optimum %.8f\n", who, length, optimal);
    std::abort();
  }
}

dynav::Heuristic HeuristicArg(const benchmark::State& state) {
  return state.range(0) == 0 ? Heuristic::kEuclidean : Heuristic::kOctile;
}

void BM_DynavAstar(benchmark::State& state) {
  const Scenario& s = Brc202d();
  const SearchOptions options{HeuristicArg(state), false};
  AstarSearch search;
  for (const MovingAiInstance& in : s.instances)
    ExpectOptimal(search.Find(s.grid, in.start, in.goal, options).length, in.optimal, "dynav");
  for (auto _ : state) {
    for (const MovingAiInstance& in : s.instances) {
      PathResult r = search.Find(s.grid, in.start, in.goal, options);
      benchmark::DoNotOptimize(r.length);
    }
  }
  state.SetItemsProcessed(state.iterations() * s.instances.size());
}

// The same 8-connected, no-corner-cutting graph as a BGL adjacency list.
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

Graph BuildGraph(const PlanningGrid& grid) {
  Graph g(grid.size());
  const int w = grid.width(), h = grid.height();
  auto free = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && !grid.IsBlocked(Cell{x, y}); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!free(x, y)) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !free(x + dx, y + dy)) continue;
          const bool diagonal = dx != 0 && dy != 0;
          if (diagonal && (!free(x + dx, y) || !free(x, y + dy))) continue;
          boost::add_edge(y * w + x, (y + dy) * w + x + dx, diagonal ? kSqrt2 : 1.0, g);
        }
    }
  return g;
}

class GridHeuristic : public boost::astar_heuristic<Graph, double> {
 public:
  GridHeuristic(int width, Cell goal, dynav::Heuristic h) : width_(width), goal_(goal), h_(h) {}
  double operator()(Vertex v) const {
    return Heuristic(h_, goal_.x - static_cast<int>(v) % width_, goal_.y - static_cast<int>(v) / width_);
  }

 private:
  int width_;
  Cell goal_;
  dynav::Heuristic h_;
};

struct GoalReached {};

// Stops the search when the goal leaves the open list, as dynav does.
class StopAtGoal : public boost::default_astar_visitor {
 public:
  explicit StopAtGoal(Vertex goal) : goal_(goal) {}
  void examine_vertex(Vertex v, const Graph&) const {
    if (v == goal_) throw GoalReached();
  }

 private:
  Vertex goal_;
};

// One BGL query; the property maps are allocated once by the caller (BGL
// still initialises every vertex of them per query).
double BoostQuery(const Graph& g, int width, const MovingAiInstance& in, dynav::Heuristic h,
                  std::vector<Vertex>* parent, std::vector<double>* dist, std::vector<double>* rank,
                  std::vector<boost::default_color_type>* color) {
  const Vertex start = in.start.y * width + in.start.x;
  const Vertex goal = in.goal.y * width + in.goal.x;
  try {
    boost::astar_search(
        g, start, GridHeuristic(width, in.goal, h),
        boost::predecessor_map(boost::make_iterator_property_map(parent->begin(), boost::get(boost::vertex_index, g)))
            .distance_map(boost::make_iterator_property_map(dist->begin(), boost::get(boost::vertex_index, g)))
            .rank_map(boost::make_iterator_property_map(rank->begin(), boost::get(boost::vertex_index, g)))
            .color_map(boost::make_iterator_property_map(color->begin(), boost::get(boost::vertex_index, g)))
            .visitor(StopAtGoal(goal)));
  } catch (const GoalReached&) {
  }
  return (*dist)[goal];
}

void BM_BoostAstar(benchmark::State& state) {
  const Scenario& s = Brc202d();
  const dynav::Heuristic h = HeuristicArg(state);
  const Graph g = BuildGraph(s.grid);
  const size_t n = boost::num_vertices(g);
  std::vector<Vertex> parent(n);
  std::vector<double> dist(n), rank(n);
  std::vector<boost::default_color_type> color(n);
  for (const MovingAiInstance& in : s.instances)
    ExpectOptimal(BoostQuery(g, s.grid.width(), in, h, &parent, &dist, &rank, &color), in.optimal, "boost");
  for (auto _ : state) {
    for (const MovingAiInstance& in : s.instances)
      benchmark::DoNotOptimize(BoostQuery(g, s.grid.width(), in, h, &parent, &dist, &rank, &color));
  }
  state.SetItemsProcessed(state.iterations() * s.instances.size());
}

BENCHMARK(BM_DynavAstar)->ArgName("octile")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoostAstar)->ArgName("octile")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Keeps each run's CPU time per iteration (the median when repeated) so main
// can print ratios; CPU time, because the benchmark machines are shared.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration || run.aggregate_name == "median")
        seconds_[run.run_name.str()] = run.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void PrintRatios() const {
    for (const char* arg : {"0", "1"}) {
      const auto dynav = seconds_.find(std::string("BM_DynavAstar/octile:") + arg);
      const auto boost = seconds_.find(std::string("BM_BoostAstar/octile:") + arg);
      if (dynav == seconds_.end() || boost == seconds_.end()) continue;
      std::printf("%s heuristic: Boost/dynav CPU time ratio %.1fx\n", arg[0] == '0' ? "euclidean" : "octile",
                  boost->second / dynav->second);
    }
  }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace
}  // namespace dynav

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  dynav::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}
