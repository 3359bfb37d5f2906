#include <map>
#include <tuple>

#include "dynav/input_error.h"
#include "report/report_files.h"

namespace dynav {

std::vector<RunRecord> MergeRecords(const std::vector<std::vector<RunRecord>>& shards,
                                    const std::vector<std::string>& shard_names) {
  const auto name = [&](size_t shard) {
    return shard < shard_names.size() ? shard_names[shard] : "shard " + std::to_string(shard + 1);
  };
  std::map<std::tuple<std::string, std::string, int>, size_t> owner;
  std::vector<RunRecord> merged;
  for (size_t s = 0; s < shards.size(); ++s) {
    for (const RunRecord& r : shards[s]) {
      const auto [at, fresh] = owner.emplace(std::tie(r.world, r.planner, r.run), s);
      if (!fresh)
        throw InputError(name(s), "world " + r.world + ", planner " + r.planner + ", run " +
                                      std::to_string(r.run) + " is also in " + name(at->second) +
                                      " (were the shards run with different --shard K/N?)");
      merged.push_back(r);
    }
  }
  SortRecords(&merged);
  return merged;
}

}  // namespace dynav
