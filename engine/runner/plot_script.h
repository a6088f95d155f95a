// Plots: periskin draws its PNG plots with matplotlib (Debian python3-matplotlib) through
// the scripts in tools/plot/. Plugins write their data as CSV and call run_plot_script in
// their finish phase. A missing python3/matplotlib gives a warning, never a failed run.
//
// Scripts are found in $PERISKIN_TOOLS_DIR/plot, else in the source tree's tools/plot
// (compiled in), else in <prefix>/share/periskin/tools/plot.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace periskin::runner {

std::filesystem::path plot_scripts_dir();

/// Runs `python3 <plot dir>/<script> args...` (no shell; /usr/bin/python3 when present,
/// $PERISKIN_PYTHON when set). Throws core::Error saying what is missing when the script,
/// python3 or matplotlib fails.
void run_plot_script_or_throw(const std::string& script, const std::vector<std::string>& args);

/// The same for plots that are extras of a run: returns false and logs a warning instead.
bool run_plot_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace periskin::runner
