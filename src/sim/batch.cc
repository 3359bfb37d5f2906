#include "dynav/batch.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "dynav/input_error.h"
#include "dynav/simulation.h"
#include "dynav/model.h"
#include "dynav/spl.h"
#include "sim/energy_guard.h"
#include "sim/obstacle_course.h"

namespace dynav {

std::vector<PlannerDef> SelectPlanners(const WorldDef& world, const std::vector<std::string>& names) {
  if (names.empty()) return world.planners;
  std::vector<PlannerDef> selected;
  for (const PlannerDef& p : world.planners)
    if (std::find(names.begin(), names.end(), p.name) != names.end()) selected.push_back(p);
  for (const std::string& name : names) {
    const bool known = std::any_of(world.planners.begin(), world.planners.end(),
                                   [&](const PlannerDef& p) { return p.name == name; });
    if (!known) {
      std::string list;
      for (const PlannerDef& p : world.planners) list += (list.empty() ? "" : ", ") + p.name;
      throw InputError(world.source_path, "world '" + world.name + "' has no planner '" + name +
                                              "' (it has " + list + ")");
    }
  }
  return selected;
}

BatchResult RunBatch(const WorldDef& world, const BatchOptions& options) {
  const std::vector<PlannerDef> planners = SelectPlanners(world, options.planners);
  std::vector<int> run_indices;
  for (int i = options.shard_index - 1; i < options.runs; i += options.shard_count)
    if (options.skip_runs.count(i) == 0) run_indices.push_back(i);

  // Slot [task][planner]: each worker writes only its own slots, so the
  // result does not depend on scheduling.
  const size_t np = planners.size();
  // Once per world, shared read-only by every worker and run: the static
  // grid, the space-time tables and the free shortest distance (for SPL).
  const std::shared_ptr<const Model> model = Model::Compile(world);
  const double shortest = model->free_shortest_distance();
  std::vector<RunRecord> records(run_indices.size() * np);
  std::vector<std::unique_ptr<RunObserver>> observers(records.size());
  std::vector<char> finished(run_indices.size(), 0);
  std::atomic<size_t> next{0};
  std::mutex report_mutex;
  int done = 0;
  std::exception_ptr failure;
  std::vector<std::string> task_failure(run_indices.size());

  auto stopping = [&] { return options.stop != nullptr && options.stop->load(); };
  auto worker = [&] {
    for (size_t task = next++; task < run_indices.size() && !stopping(); task = next++) {
      try {
        // The run's obstacles, simulated once for all its planners when they
        // can share them (SharedCourse).
        const std::shared_ptr<ObstacleCourse> course = np > 1 ? SharedCourse(model->world(), run_indices[task]) : nullptr;
        for (size_t p = 0; p < np; ++p) {
          const size_t slot = task * np + p;
          if (options.observer) observers[slot] = options.observer(planners[p], run_indices[task]);
          records[slot] = SimulateRun(model, planners[p], run_indices[task], observers[slot].get(),
                                      options.factory, course);
          records[slot].spl = Spl(shortest, records[slot]);
        }
      } catch (const EnergyGuardFailure& e) {
        // One run's physics failed: leave its index unfinished, keep the rest.
        std::lock_guard<std::mutex> lock(report_mutex);
        task_failure[task] = e.what();
        continue;
      } catch (...) {
        std::lock_guard<std::mutex> lock(report_mutex);
        if (!failure) failure = std::current_exception();
        next = run_indices.size();  // stop the other workers early
        return;
      }
      std::lock_guard<std::mutex> lock(report_mutex);
      finished[task] = 1;
      ++done;
      if (options.finished)
        options.finished(std::vector<RunRecord>(records.begin() + task * np, records.begin() + (task + 1) * np));
      if (options.progress) options.progress(done, static_cast<int>(run_indices.size()));
    }
  };
  const int threads = std::max(1, std::min<int>(options.jobs, static_cast<int>(run_indices.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  // Planner-major order: (planner, run).
  BatchResult result;
  result.runs_done = done;
  result.runs_total = static_cast<int>(run_indices.size());
  for (const std::string& f : task_failure)
    if (!f.empty()) result.failures.push_back(f);
  result.interrupted = done < result.runs_total;
  result.records.reserve(records.size());
  for (size_t p = 0; p < np; ++p) {
    for (size_t task = 0; task < run_indices.size(); ++task) {
      if (!finished[task]) continue;
      result.records.push_back(records[task * np + p]);
      if (options.observer) result.observers.push_back(std::move(observers[task * np + p]));
    }
  }
  return result;
}

}  // namespace dynav
