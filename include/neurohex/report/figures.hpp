#pragma once
/// @file figures.hpp
/// The report's figures, the last step: each figure's data as CSV text (from the typed
/// results), written next to the PNG its plot script (scripts/plots/NAME.py) draws from it.
#include <filesystem>
#include <string>
#include <vector>

#include "neurohex/report/results.hpp"

namespace neurohex::report {

/// One figure: its file name (without extension), plot script, CSV data and caption.
struct Figure {
  std::string name;
  std::string script;
  std::string csv;
  std::string caption;
};

/// Every figure the results hold, in the order the stages ran.
std::vector<Figure> figures_of(const Results& results);

/// The per-run rows of a table (ablations.csv, gait_matrix.csv).
std::string run_rows_csv(const std::vector<RunRow>& rows);

/// How the plot scripts are run.
struct PlotTool {
  std::string python = "/usr/bin/python3";
  std::filesystem::path scripts;  ///< folder of the plot scripts
};

/// Runs `python script csv png` (no shell; its output goes to png + ".log", removed on
/// success); true when it exited 0 and the PNG exists.
bool run_plot(const PlotTool& tool, const std::string& script, const std::filesystem::path& csv,
              const std::filesystem::path& png);

/// A figure written into the report folder: its Markdown block and whether the PNG exists.
struct WrittenFigure {
  std::string name;
  std::string markdown;
  bool plotted = false;
};

/// Writes out/NAME.csv (atomically) and plots out/NAME.png; a failed plot adds a note.
WrittenFigure write_figure(const Figure& figure, const std::filesystem::path& out,
                           const PlotTool& tool, std::vector<std::string>& notes);

}  // namespace neurohex::report
