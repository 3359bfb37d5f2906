// A fixed set of std::threads that split a loop over indices with the
// calling thread, for VectorSim's batched steps.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dynav_python {

class WorkerPool {
 public:
  // threads counts the calling thread: WorkerPool(1) starts none.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls body(i) for every i in [0, n), each index once, on the pool's
  // threads and the caller's; returns when all are done. The first exception
  // a call throws is rethrown here (the other indices still run).
  void ParallelFor(int n, const std::function<void(int)>& body);

 private:
  void WorkerLoop(int worker);
  // Runs the contiguous share `part` of [0, n_) of the current loop.
  void RunPart(int part);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable finished_;
  const std::function<void(int)>* body_ = nullptr;
  int n_ = 0;
  long generation_ = 0;  // one per ParallelFor, so a worker runs each loop once
  int pending_ = 0;      // workers still in the current loop
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace dynav_python
