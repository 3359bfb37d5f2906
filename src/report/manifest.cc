#include "report/manifest.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "base/text_input.h"
#include "report/build_info.h"
#include "dynav/input_error.h"
#include "report/sha256.h"
#include "report/json_writer.h"

namespace dynav {
namespace {

namespace fs = std::filesystem;

struct Invocation {
  std::vector<std::string> argv;
  std::string started;
  std::string cwd;
};

Invocation& TheInvocation() {
  static Invocation invocation;
  return invocation;
}

std::string UtcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

void WriteWorld(const ManifestWorld& w, report::JsonWriter* json) {
  json->Key("world");
  json->BeginObject();
  json->Field("file", "world.yaml");
  json->Field("name", w.name);
  json->Field("seed", std::to_string(w.seed));  // a string: seeds reach 2^64, past JSON's exact integers
  json->Field("runs", w.runs);
  json->Key("planners");
  json->BeginArray();
  for (const std::string& p : w.planners) json->String(p);
  json->EndArray();
  json->Field("shard", std::to_string(w.shard_index) + "/" + std::to_string(w.shard_count));
  json->EndObject();
}

}  // namespace

void RecordInvocation(int argc, const char* const* argv) {
  Invocation& inv = TheInvocation();
  inv.argv.assign(argv, argv + argc);
  inv.started = UtcNow();
  std::error_code ec;
  inv.cwd = fs::current_path(ec).string();
}

std::string FormatManifestJson(const Manifest& manifest, const std::string& folder,
                               const std::string& self_name) {
  const Invocation& inv = TheInvocation();
  report::JsonWriter json;
  json.BeginObject();
  json.Field("manifest_version", 1);
  json.Key("dynav");
  json.BeginObject();
  json.Field("version", DynavVersion());
  json.Field("commit", DynavCommit());
  json.EndObject();
  json.Field("command", manifest.command);
  json.Key("command_line");
  json.BeginArray();
  for (const std::string& arg : inv.argv) json.String(arg);
  json.EndArray();
  json.Field("cwd", inv.cwd);
  json.Field("started", inv.started.empty() ? "unknown" : inv.started);
  json.Field("finished", UtcNow());
  json.Field("host", HostName());
  json.Field("cores", std::max(1u, std::thread::hardware_concurrency()));
  if (manifest.has_world) WriteWorld(manifest.world, &json);
  if (manifest.partial) {
    json.Field("partial", true);
    json.Key("missing_runs");
    json.BeginArray();
    for (int run : manifest.missing_runs) json.Integer(run);
    json.EndArray();
  }
  json.Key("sources");
  json.BeginArray();
  for (const ManifestSource& s : manifest.sources) {
    json.BeginObject();
    json.Field("role", s.role);
    json.Field("path", s.path);
    json.Field("sha256", s.sha256);
    json.EndObject();
  }
  json.EndArray();
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder)) {
    const std::string name = fs::relative(entry.path(), folder).generic_string();
    if (entry.is_regular_file() && name != self_name) files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  json.Key("outputs");
  json.BeginArray();
  for (const std::string& name : files) {
    const std::string path = (fs::path(folder) / name).string();
    json.BeginObject();
    json.Field("file", name);
    json.Field("bytes", static_cast<std::int64_t>(fs::file_size(path)));
    json.Field("sha256", Sha256OfFile(path));
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.Finish();
}

ManifestRecord ReadManifest(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(path, "missing: the folder was written by an older dynav or by hand; "
                           "rerun the command that made it");
  const std::string text = ReadTextFile(path, "file");
  ManifestRecord record;
  record.path = path;
  try {
    const nlohmann::json doc = nlohmann::json::parse(text);
    record.version = doc.at("dynav").at("version").get<std::string>();
    record.commit = doc.at("dynav").at("commit").get<std::string>();
    record.command = doc.at("command").get<std::string>();
    if (doc.contains("world")) {
      const std::string shard = doc.at("world").at("shard").get<std::string>();
      if (std::sscanf(shard.c_str(), "%d/%d", &record.shard_index, &record.shard_count) != 2)
        throw InputError(path, "world.shard is '" + shard + "', expected K/N");
    }
    record.partial = doc.value("partial", false);
    for (const nlohmann::json& output : doc.at("outputs"))
      record.output_sha256[output.at("file").get<std::string>()] = output.at("sha256").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("not a dynav manifest: ") + e.what());
  }
  return record;
}

}  // namespace dynav
