#pragma once
// Runs hil-tire-plot.py (installed next to hil-tire) on a curve CSV to draw a PNG.
#include <filesystem>
#include <string>

namespace hil::tools {

// The script next to the running executable.
std::filesystem::path plot_script_path();

// /usr/bin/python3 (else python3 on PATH) SCRIPT CSV PNG TITLE; returns "" on success, else what
// went wrong (python3 or matplotlib missing, script failure).
std::string run_plot_script(const std::filesystem::path& script, const std::filesystem::path& csv,
                            const std::filesystem::path& png, const std::string& title);

}  // namespace hil::tools
