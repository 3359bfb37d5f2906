// One ORCA step of the paper's 250-agent circle (van den Berg et al. 2011:
// agents on a circle of radius 200, each heading for the
// antipodal point; neighbour distance 15, max neighbours 10, time horizon
// 10, radius 1.5, max speed 2, preferred speed 1, time step 0.25).
//
//   build/bench/orca_bench --benchmark_counters_tabular=true
//
// BM_OrcaCircleStep/0 times the step of the agents as placed (each sees its
// two neighbours on the circle); /760 the step after 760 steps, when the
// whole crowd is packed around the centre (215 of the 250 agents on the 3-D
// program), among the slowest steps of the run. Each iteration is the new velocity of all 250 agents: the
// k-d tree built once, then neighbours, half-planes and linear programs per
// agent (OrcaVelocities); `per_agent` is that over 250,
// in seconds (1.2u: 1.2 us).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "plan/orca.h"

namespace dynav {
namespace {

constexpr int kAgents = 250;
constexpr double kTimeStep = 0.25;

struct Circle {
  std::vector<OrcaAgent> agents;
  std::vector<Vec2> goals;
};

void SetPreferred(Circle* c) {
  for (size_t i = 0; i < c->agents.size(); ++i) {
    const Vec2 to_goal = c->goals[i] - c->agents[i].position;
    c->agents[i].pref_velocity = to_goal.norm() > 1.0 ? Vec2(to_goal.normalized()) : to_goal;
  }
}

Circle CircleAfter(int steps, const OrcaParams& params) {
  Circle c;
  constexpr double kPi = 3.14159265358979323846;
  for (int i = 0; i < kAgents; ++i) {
    OrcaAgent a;
    a.position = 200.0 * Vec2(std::cos(2 * kPi * i / kAgents), std::sin(2 * kPi * i / kAgents));
    a.radius = 1.5, a.max_speed = 2.0;
    c.agents.push_back(a);
    c.goals.push_back(-a.position);
  }
  for (int s = 0; s < steps; ++s) {
    SetPreferred(&c);
    const std::vector<Vec2> v = OrcaVelocities(c.agents, {}, params, kTimeStep);
    for (size_t i = 0; i < c.agents.size(); ++i) {
      c.agents[i].velocity = v[i];
      c.agents[i].position += v[i] * kTimeStep;
    }
  }
  SetPreferred(&c);
  return c;
}

void BM_OrcaCircleStep(benchmark::State& state) {
  OrcaParams params;  // the paper's: 15, 10, 10, 10
  const Circle c = CircleAfter(static_cast<int>(state.range(0)), params);
  for (auto _ : state) {
    std::vector<Vec2> v = OrcaVelocities(c.agents, {}, params, kTimeStep);
    benchmark::DoNotOptimize(v.data());
  }
  // Seconds per agent (printed with an SI prefix: 1.2u is 1.2 us).
  state.counters["per_agent"] = benchmark::Counter(static_cast<double>(state.iterations()) * kAgents,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OrcaCircleStep)->Arg(0)->Arg(760)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dynav

BENCHMARK_MAIN();
