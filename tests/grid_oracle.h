// An independent reference for 8-connected grid paths, for tests only: a plain
// Dijkstra over an adjacency list built from scratch, and a path checker.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace dynav::testing {

// A grid as the oracle sees it: blocked[y * width + x] != 0. The source cell
// counts as free, as it does for AstarSearch.
struct OracleGrid {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> blocked;

  bool Inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  int Index(int x, int y) const { return y * width + x; }
};

struct OracleEdge {
  int to;
  double length;
};

inline std::vector<std::vector<OracleEdge>> BuildAdjacency(const OracleGrid& grid, int source) {
  auto free = [&](int x, int y) {
    return grid.Inside(x, y) && (grid.Index(x, y) == source || !grid.blocked[grid.Index(x, y)]);
  };
  std::vector<std::vector<OracleEdge>> edges(grid.width * grid.height);
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (!free(x, y)) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !free(x + dx, y + dy)) continue;
          const bool diagonal = dx != 0 && dy != 0;
          if (diagonal && (!free(x + dx, y) || !free(x, y + dy))) continue;
          edges[grid.Index(x, y)].push_back({grid.Index(x + dx, y + dy), diagonal ? std::sqrt(2.0) : 1.0});
        }
      }
    }
  }
  return edges;
}

// Shortest distances from source; entering cell i costs length * factors[i]
// when factors is not empty. Unreachable cells get infinity.
inline std::vector<double> OracleDistances(const OracleGrid& grid, int source,
                                           const std::vector<float>& factors = {}) {
  const auto edges = BuildAdjacency(grid, source);
  std::vector<double> dist(edges.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[source] = 0.0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, at] = queue.top();
    queue.pop();
    if (d > dist[at]) continue;
    for (const OracleEdge& e : edges[at]) {
      const double next = d + e.length * (factors.empty() ? 1.0 : factors[e.to]);
      if (next < dist[e.to]) {
        dist[e.to] = next;
        queue.push({next, e.to});
      }
    }
  }
  return dist;
}

// Empty when path (cells as x,y pairs) starts at source, uses only free cells
// and moves to an 8-neighbour without cutting a blocked corner; otherwise what
// is wrong. *length receives its geometric length.
inline std::string CheckPath(const OracleGrid& grid, const std::vector<std::pair<int, int>>& path,
                             std::pair<int, int> source, double* length) {
  auto free = [&](int x, int y) {
    return grid.Inside(x, y) && (std::make_pair(x, y) == source || !grid.blocked[grid.Index(x, y)]);
  };
  *length = 0.0;
  if (path.empty()) return "empty path";
  if (path.front() != source) return "path does not start at the start";
  for (size_t i = 0; i < path.size(); ++i) {
    const auto [x, y] = path[i];
    const std::string where = " at step " + std::to_string(i);
    if (!free(x, y)) return "blocked cell" + where;
    if (i == 0) continue;
    const int dx = x - path[i - 1].first;
    const int dy = y - path[i - 1].second;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) return "not a neighbour" + where;
    if (dx != 0 && dy != 0) {
      if (!free(x - dx, y) || !free(x, y - dy)) return "corner cut" + where;
      *length += std::sqrt(2.0);
    } else {
      *length += 1.0;
    }
  }
  return "";
}

}  // namespace dynav::testing
