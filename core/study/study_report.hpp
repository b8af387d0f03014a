#pragma once
// Monte Carlo and robust-tuning results to files (docs/model.md §11; docs/uncertainty.md shows each):
// monte-carlo.json/.md, <case>-mc.csv, robust.json/.md. A score over a population that had no run
// left (all diverged) is null in JSON and "diverged" in text: never a number.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/case_run.hpp"
#include "scenario/scenario.hpp"
#include "study/monte_carlo.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {

/// One case's Monte Carlo evaluation as reports show it.
struct MonteCarloCase {
  Scenario scenario;         ///< the nominal scenario, with the gains evaluated and its uncertainty
  RunSummary nominal;        ///< the gains on the nominal robot
  std::shared_ptr<const RunLog> log;  ///< its log, for figures (may be null)
  MonteCarloResult result;   ///< on the population
  std::uint64_t seed = 0;    ///< the population's
};

/// A population's result beside the nominal run it belongs to (the window's band, a
/// --monte-carlo case): the run's scenario and summary, its log (may be null), the population's seed.
MonteCarloCase monteCarloCaseOf(const CaseRun& nominal, std::shared_ptr<const RunLog> log, MonteCarloResult result,
                                std::uint64_t seed);

/// <case>-mc.csv: sample,KEY…,status,diverged_at_s,mse_x,mse_y,mse_theta,itae,saturation; the
/// scores of a diverged sample are empty cells.
std::string monteCarloCsv(const MonteCarloResult& result);
nlohmann::json monteCarloJson(const std::vector<MonteCarloCase>& cases, const std::string& version);
/// `figures[i]`: the file names to embed for case i.
std::string monteCarloMarkdown(const std::vector<MonteCarloCase>& cases, const std::string& version,
                               const std::vector<std::vector<std::string>>& figures);
/// The table printed after a Monte Carlo run: case, samples, diverged, p95 MSE x/y/θ, median ITAE.
std::string monteCarloTable(const std::vector<MonteCarloCase>& cases);

/// Item 5 of robust tuning: one case's nominal-tuned and robust-tuned gains, each on the nominal
/// robot and on a fresh population.
struct RobustValidation {
  std::string name;
  ControllerParams nominal_tuned, robust_tuned;
  std::shared_ptr<const TuningRecord> nominal_record, robust_record;
  MonteCarloCase nominal, robust;  ///< the two gain sets on the same fresh population
};
nlohmann::json robustJson(const std::vector<RobustValidation>& cases, const std::string& version);
std::string robustMarkdown(const std::vector<RobustValidation>& cases, const std::string& version);
std::string robustTable(const std::vector<RobustValidation>& cases);

}  // namespace wmr
