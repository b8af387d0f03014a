#pragma once
// Results to files: the run's time series as CSV, the report as JSON, Markdown and CSV.

#include <filesystem>
#include <stop_token>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "scenario/case_run.hpp"
#include "scenario/scenario.hpp"
#include "sim/run_log.hpp"
#include "sim/simulator.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {

/// A simulated case as a report shows it: the run, and where its gains came from.
struct CaseResult : CaseRun {
  CaseResult() = default;
  CaseResult(CaseRun run, std::shared_ptr<const TuningRecord> record = {})
      : CaseRun(std::move(run)), tuning(std::move(record)) {}
  std::shared_ptr<const TuningRecord> tuning;  ///< set when the gains came from tuning (shared when joint)
};

/// CSV with the header t,x,y,theta,…,lyapunov and one row per logged sample, every number in
/// the shortest text that reads back to the same double.
std::string runCsv(const RunLog& log, bool plant_columns = false);

/// The report object of one case. A diverged case has status "diverged", its time in
/// diverged_at_s, and null in place of every score: a diverged run is never a number.
nlohmann::json caseReportJson(const CaseResult& result);

/// The tuning object of a report: preset, options, seed, evaluations, wall time, best fitness
/// (null when the best run diverged: never its internal score), status, and for the target
/// objective the channels left out with their floors.
nlohmann::json tuningJson(const TuningRecord& record);

/// One row per iteration: iteration,evaluations,best_fitness,mean_fitness,diversity,Kp,…,k4
/// (the global best's gains). A fitness cell is empty where the value is a diverged run's score.
std::string psoHistoryCsv(const TuningRecord& record);

/// "Kp = 1, Ki = 0, …" for reports.
std::string gainsText(const Gains& gains);
/// "k1 = 0.3, …, lambda = 1" for the parameters `which` marks, exact (shortest round-trip).
std::string parametersText(const ControllerParams& params, const ParameterMask& which);

/// The whole report: { program, version, cases: [ … ] }.
nlohmann::json reportJson(const std::vector<CaseResult>& results, const std::string& version);

/// Figures to embed in report.md, by relative file name.
struct ReportFigures {
  std::vector<std::vector<std::string>> per_case;  ///< same order as the results
  std::vector<std::string> convergence;             ///< one per tuning record
};

/// report.md: per case a table of our MSE x/y/θ, the paper's and the improvement in %, the status,
/// the settings that produced it, the tuning summary, and the figures.
std::string reportMarkdown(const std::vector<CaseResult>& results, const std::string& version,
                           const ReportFigures& figures);

/// report.csv: one row per case with its scores and the settings that produced it. Scores of a
/// diverged case are empty cells.
std::string reportCsv(const std::vector<CaseResult>& results, const std::string& version);

}  // namespace wmr
