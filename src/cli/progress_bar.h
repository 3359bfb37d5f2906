// A one-line progress bar on stderr (runs done, rate, ETA), drawn only when
// stderr is a terminal.
#pragma once

#include <chrono>
#include <string>

namespace dynav::cli {

class ProgressBar {
 public:
  // label: what is being counted, e.g. the world's name. quiet suppresses it.
  ProgressBar(std::string label, bool quiet);
  ~ProgressBar();

  void Update(int done, int total);
  // Clears the line.
  void Finish();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace dynav::cli
