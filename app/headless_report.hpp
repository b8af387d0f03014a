#pragma once
// The headless report: simulate each scenario, write DIR/<case>.csv and DIR/report.json
// (atomically) and print a table of our MSE beside the paper's.

#include <filesystem>
#include <iosfwd>
#include <stop_token>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "io/comparison_io.hpp"
#include "io/report_io.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

/// Applies the command-line overrides and re-validates; errors are prefixed with the case name.
void applyOverrides(Scenario& scenario, const RunOverrides& overrides);

/// Tunes each scenario (or all jointly) with the request's PSO, then simulates the tuned gains.
/// Progress goes to `progress`: a bar redrawn in place when it is a terminal, one line per
/// iteration otherwise. A stop request ends the run that is going on with its best so far
/// (status "cancelled") and skips the rest.
std::vector<CaseResult> tuneCases(const std::vector<Scenario>& scenarios, const TuningRequest& request,
                                  std::ostream& progress, bool progress_is_terminal, std::stop_token stop);

/// Writes the CSVs (and DIR/<label>-pso.csv for tuned runs) and report.json into out_dir (created if missing) and prints the table to
/// `table`. Throws std::runtime_error on an I/O failure. Returns the exit code: 0 when every
/// case is ok, 1 when the report was written but some case diverged.
/// A file to write beside the report (a figure), by name inside the output folder.
struct ExtraFile {
  std::string name;
  std::string content;
};

/// Writes the files as the folder's whole content, replacing an earlier run's set (io/output_folder.hpp);
/// the contents are all computed before.
void writeOutputs(const std::filesystem::path& out_dir, const std::vector<std::pair<std::filesystem::path, std::string>>& files);

/// --compare: each scenario with each controller (tuned first when `tune` is given), the runs named
/// "<case>-<controller>".
std::vector<ComparisonCase> compareControllers(const std::vector<Scenario>& scenarios,
                                               const std::vector<std::string>& controllers, const TuningRequest* tune,
                                               std::ostream& progress, bool progress_is_terminal, std::stop_token stop);

/// Writes compare.md, compare.json, compare.csv, the runs' CSVs (and PSO histories) and the
/// figures; prints the comparison table. Returns 0, or 1 if a run diverged.
int writeComparisonReport(const std::vector<ComparisonCase>& cases, const std::filesystem::path& out_dir,
                          const std::string& version, std::ostream& table, const std::vector<ExtraFile>& figures,
                          const std::vector<std::vector<std::string>>& figure_names);

int writeHeadlessReport(const std::vector<CaseResult>& results, const std::filesystem::path& out_dir,
                        const std::string& version, std::ostream& table, const std::vector<ExtraFile>& extra = {},
                        const ReportFigures& figures = {});

/// The table printed to stdout: case, status, our MSE x/y/θ, the paper's.
std::string reportTable(const std::vector<CaseResult>& results);

}  // namespace wmr
