#include "sim/disk_tracker.h"

#include <algorithm>
#include <tuple>

namespace dynav {

void DiskTracker::Update(int tick, const std::vector<DiskEstimate>& disks, std::vector<SensedObstacle>* tracked) {
  if (tick == tick_) {
    next_id_ = previous_next_id_;  // replace tick's estimates
  } else {
    previous_ = std::move(current_);
    previous_tick_ = tick_;
    tick_ = tick;
    previous_next_id_ = next_id_;
  }
  // Only the tick right before gives a velocity; after a gap (none sensed)
  // every estimate starts afresh.
  const bool consecutive = previous_tick_ == tick - 1;
  std::vector<std::tuple<double, size_t, size_t>> pairs;  // distance, this tick's, previous
  if (consecutive)
    for (size_t i = 0; i < disks.size(); ++i)
      for (size_t j = 0; j < previous_.size(); ++j) {
        const double d = (disks[i].centre - previous_[j].position).norm();
        if (d < gate_) pairs.emplace_back(d, i, j);
      }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> match(disks.size(), -1);
  std::vector<char> taken(previous_.size(), 0);
  for (const auto& [d, i, j] : pairs)
    if (match[i] < 0 && !taken[j]) {
      match[i] = static_cast<int>(j);
      taken[j] = 1;
    }
  current_.clear();
  for (size_t i = 0; i < disks.size(); ++i) {
    SensedObstacle s;
    s.position = disks[i].centre;
    s.radius = disks[i].radius;
    if (match[i] >= 0) {
      const SensedObstacle& before = previous_[static_cast<size_t>(match[i])];
      s.id = before.id;
      s.velocity = s.position - before.position;
    } else {
      s.id = next_id_++;
    }
    current_.push_back(s);
  }
  *tracked = current_;
}

}  // namespace dynav
