// Per-cell cost factors on top of the planning grid (algorithm B's repulsion).
#pragma once

#include <algorithm>
#include <vector>

namespace dynav {

// Entering cell i costs (move length) x Factor(i). Factors start at 1; the
// layer remembers which cells it changed, so Reset() is cheap and the shaded
// cells can be drawn.
class CostLayer {
 public:
  CostLayer() = default;
  explicit CostLayer(int size) { Resize(size); }

  void Resize(int size) {
    factors_.assign(size, 1.0f);
    touched_.clear();
    min_factor_ = 1.0f;
  }

  void Reset() {
    for (int i : touched_) factors_[i] = 1.0f;
    touched_.clear();
    min_factor_ = 1.0f;
  }

  float Factor(int index) const { return factors_[index]; }
  void SetFactor(int index, float factor) {
    if (factors_[index] == 1.0f) touched_.push_back(index);
    factors_[index] = factor;
    min_factor_ = std::min(min_factor_, factor);
  }

  bool empty() const { return touched_.empty(); }
  // Smallest factor set: A* scales its heuristic by it to stay admissible.
  float min_factor() const { return min_factor_; }
  const std::vector<int>& touched() const { return touched_; }
  const std::vector<float>& factors() const { return factors_; }

 private:
  std::vector<float> factors_;
  std::vector<int> touched_;
  float min_factor_ = 1.0f;
};

}  // namespace dynav
