// Running the plotting script of `dynav sweep` (scripts/sweep_plots.py,
// matplotlib from Debian's python3-matplotlib).
#pragma once

#include <string>

namespace dynav::cli {

// The script: $DYNAV_PLOT_SCRIPT, else the source tree's (compiled in), else
// the installed share/dynav copy next to this dynav.
std::string PlotScriptPath();

// Runs python3 (/usr/bin/python3, or $DYNAV_PYTHON) on the script with
// sweep_csv and out_dir; returns "" on success, else why it failed.
std::string RunPlotScript(const std::string& sweep_csv, const std::string& out_dir, const std::string& title);

}  // namespace dynav::cli
