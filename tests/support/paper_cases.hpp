#pragma once
// Test helpers: the shipped scenario files and one-call simulation of a scenario.

#include <functional>
#include <istream>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "sim/run_log.hpp"
#include "sim/simulator.hpp"
#include "tuning/tuning_request.hpp"

namespace wmr::testing {

/// wmr::kPaperCases as strings, for loops and messages.
inline const std::vector<std::string> kPaperCaseNames(kPaperCases.begin(), kPaperCases.end());

/// Loads share/scenarios/NAME.json from the source tree.
Scenario loadPaperCase(const std::string& name);

/// Runs a scenario on its plant with its own controller (optionally another one by name) and returns the summary.
RunSummary simulate(const Scenario& scenario, RunLog* log = nullptr, const std::string& controller = "");

/// A PSO tuning request with these options and seed, the rest the defaults.
TuningRequest requestWith(const PsoOptions& pso, std::uint64_t seed = 1, const TuningOptions& tuning = {});

/// The largest |v|, |ω| and wheel |τ| of a time series CSV (the run's CSV: header, then one row
/// per sample), read back from its text as a user's script would.
struct CsvPeaks {
  double v = 0, omega = 0, tau = 0;
  std::string header;
};
CsvPeaks peaksOfTimeSeriesCsv(std::istream& csv);

/// The message of the std::invalid_argument that f throws, or "(no exception)".
std::string invalidArgumentMessage(const std::function<void()>& f);

}  // namespace wmr::testing
