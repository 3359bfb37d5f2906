// manifest.json: what made an output folder (docs/PROVENANCE.md).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace dynav {

// The command line and start time of this process. main() records them
// first thing; a manifest written without it says so.
void RecordInvocation(int argc, const char* const* argv);

// Where an output's data came from: the world file, a map, a shard folder.
struct ManifestSource {
  std::string role;  // "world", "map", "shard"
  std::string path;  // as given, relative to the manifest's "cwd" unless absolute
  std::string sha256;
};

// The world as this folder's runs were made (the copy is world.yaml).
struct ManifestWorld {
  std::string name;
  std::uint64_t seed = 0;
  int runs = 0;
  std::vector<std::string> planners;
  int shard_index = 1;  // --shard K/N; 1/1 when the whole batch ran
  int shard_count = 1;
};

struct Manifest {
  std::string command;  // "run", "merge", "paper", "render"
  bool has_world = false;
  ManifestWorld world;
  std::vector<ManifestSource> sources;
  // merge --partial of shards that lack runs: says so, and which run indices.
  bool partial = false;
  std::vector<int> missing_runs;
};

// The manifest of the files under folder: each regular file (recursively;
// all but self_name, the manifest's own name) with its size and SHA-256,
// besides dynav's version and commit, the command line, the start and end
// time (UTC), host and core count.
std::string FormatManifestJson(const Manifest& manifest, const std::string& folder,
                               const std::string& self_name = "manifest.json");

// What merge and --resume read back from a manifest.
struct ManifestRecord {
  std::string path;
  std::string version;
  std::string commit;
  std::string command;
  int shard_index = 1;
  int shard_count = 1;
  bool partial = false;
  std::map<std::string, std::string> output_sha256;  // file -> digest
};

// Reads a manifest.json; a missing or malformed one is an InputError.
ManifestRecord ReadManifest(const std::string& path);

}  // namespace dynav
