#include "cli/sweep_plots.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "cli/installed_data.h"

namespace dynav::cli {

namespace fs = std::filesystem;

std::string PlotScriptPath() {
  if (const char* given = std::getenv("DYNAV_PLOT_SCRIPT")) return given;
  std::error_code error;
#ifdef DYNAV_SOURCE_PLOT_SCRIPT
  if (fs::exists(DYNAV_SOURCE_PLOT_SCRIPT, error)) return DYNAV_SOURCE_PLOT_SCRIPT;
#endif
  return InstalledDataPath("sweep_plots.py");
}

std::string RunPlotScript(const std::string& sweep_csv, const std::string& out_dir, const std::string& title) {
  const char* python_env = std::getenv("DYNAV_PYTHON");
  const std::string python = python_env ? python_env : (fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3");
  const std::string script = PlotScriptPath();
  std::vector<std::string> argv_text = {python, script, sweep_csv, out_dir, "--title", title};
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t child = ::fork();
  if (child < 0) return std::string("cannot start ") + python + ": " + std::strerror(errno);
  if (child == 0) {
    ::execvp(argv[0], argv.data());
    std::_Exit(127);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return "cannot run " + python;
  return python + " " + script + " failed (status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
         "; Debian: apt-get install python3-matplotlib)";
}

}  // namespace dynav::cli
