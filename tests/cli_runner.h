// Runs the dynav executable from a test and captures what it prints.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace dynav::testing {

struct CliResult {
  int status = -1;  // exit status
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The path in single quotes, for a command line (test paths hold no quote).
inline std::string Quote(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// A fresh empty folder under the system's temporary folder.
inline std::filesystem::path FreshTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dynav-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Every entry under folder, files with their bytes: a stray or changed file
// shows. Staging folders beside an output folder (".NAME.staging-XXXXXX",
// what a killed dynav leaves) are left out: they are not outputs.
inline std::map<std::string, std::string> Snapshot(const std::filesystem::path& folder, bool list_folders = true) {
  std::map<std::string, std::string> entries;
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
    const std::string name = std::filesystem::relative(e.path(), folder).string();
    if (name[0] == '.' && name.substr(0, name.find('/')).find(".staging-") != std::string::npos) continue;
    if (e.is_regular_file()) entries[name] = ReadFile(e.path());
    else if (list_folders) entries[name] = "(folder)";
  }
  return entries;
}

// Every output file of a folder but the manifests and timings (times, hosts,
// command lines), relative path -> bytes: what two runs of one experiment
// must share byte for byte.
inline std::map<std::string, std::string> Outputs(const std::filesystem::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name != "manifest.json" && name != "timings.csv")
      files[std::filesystem::relative(entry.path(), folder).string()] = ReadFile(entry.path());
  }
  return files;
}

// Runs `dynav ARGS` (ARGS already shell-quoted as needed) from the source
// tree, with env (e.g. "NAME=value") set for it.
inline CliResult RunDynav(const std::string& args, const std::string& env = "") {
  const auto err_path = std::filesystem::temp_directory_path() /
                        ("dynav-test-stderr-" + std::to_string(::getpid()));
  const std::string command = std::string("cd '" DYNAV_SOURCE_DIR "' && ") + env + " '" DYNAV_EXE "' " + args +
                              " 2>'" + err_path.string() + "'";
  CliResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) result.out.append(buffer, n);
  const int raw = ::pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.err = ReadFile(err_path);
  std::filesystem::remove(err_path);
  return result;
}

}  // namespace dynav::testing
