#pragma once
// The headless run of wmr-tuner as one object: the scenarios the command line names, simulated
// or tuned (or compared across controllers), the figures rendered into memory, and every file
// written atomically once all of it is computed. main.cpp only builds it and calls run().
//
// Exit codes: 0 success; 1 the report was written but some case diverged; 2 bad input or an I/O
// error (thrown as an exception; main prints it in one line); 130 interrupted (the report holds
// what was finished).

#include <iosfwd>
#include <stop_token>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "headless_report.hpp"
#include "scenario_catalog.hpp"
#include "study/study_report.hpp"

namespace wmr {

class HeadlessRun {
 public:
  /// progress: where tuning reports each iteration (redrawn in place when it is a terminal).
  HeadlessRun(const CommandLine& command_line, const ScenarioCatalog& catalog, std::string version,
              std::ostream& table, std::ostream& progress, bool progress_is_terminal);

  /// Runs to the end; a stop request ends the tuning (or comparison) with what it has, and the
  /// report of that is still written. Returns the exit code.
  int run(std::stop_token stop);

 private:
  std::vector<Scenario> scenarios() const;  ///< resolved, each with the command line's overrides
  void checkOutputFolder() const;           ///< fails now on an unwritable folder, not after minutes of tuning
  int report(const std::vector<Scenario>& scenarios, std::stop_token stop);
  int compare(const std::vector<Scenario>& scenarios, std::stop_token stop);
  /// --robust: the same tuning on the nominal robot, then both gain sets on a fresh population.
  std::vector<RobustValidation> validateRobust(const std::vector<Scenario>& scenarios,
                                               const std::vector<CaseResult>& robust, std::stop_token stop);
  /// --monte-carlo: each result's gains on its population; the files (reports, CSVs, figures) are
  /// added to `files`; returns the table to print.
  std::string monteCarlo(const std::vector<CaseResult>& results, std::vector<ExtraFile>& files, std::stop_token stop);

  const CommandLine& cl_;
  const ScenarioCatalog& catalog_;
  std::string version_;
  std::ostream& table_;
  std::ostream& progress_;
  bool progress_is_terminal_;
  bool interrupted_ = false;  ///< a stop request cut the tuning or the comparison short
};

}  // namespace wmr
