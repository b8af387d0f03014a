#include "headless_report.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "control/controller.hpp"
#include "io/output_folder.hpp"
#include "common/value_check.hpp"
#include "sim/simulator.hpp"
#include "study/robust_tuning.hpp"

namespace wmr {

namespace fs = std::filesystem;

void applyOverrides(Scenario& s, const RunOverrides& o) {
  try {
    s = applyScenarioSettings(s, o.settings);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(s.name + ": " + e.what());
  }
  if (o.controller) s.controller = o.controller;
  ControllerParams params = s.params();
  for (const auto& [index, value] : o.gains) params.set(index, value);
  s.setTunable(params);
  if (o.duration_s) s.simulation.duration_s = *o.duration_s;
  if (o.sample_period_s) s.simulation.sample_period_s = *o.sample_period_s;
  if (o.step_s) s.simulation.step_s = *o.step_s;
  if (o.integrator) s.simulation.integrator = *o.integrator;
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(s.name + ": " + e.what());
  }
}


std::vector<CaseResult> tuneCases(const std::vector<Scenario>& scenarios, const TuningRequest& request,
                                  std::ostream& progress, bool progress_is_terminal, std::stop_token stop) {
  std::vector<std::vector<Scenario>> groups;
  if (request.joint) {
    groups.push_back(scenarios);
  } else {
    for (const Scenario& s : scenarios) groups.push_back({s});
  }
  const auto observer = [&](const TuningProgress& p) {
    const std::string& label = p.label;
    const OptimiserIteration& it = p.iteration;
    const double total = static_cast<double>(p.total_iterations);
    const double done = static_cast<double>(it.iteration);
    const double eta = remainingSeconds(it, p.total_iterations);
    const std::string best = fitnessText(it.global_best_fitness);
    const char* fitness = best.c_str();
    char line[200];
    if (progress_is_terminal) {
      const int width = 24, filled = static_cast<int>(width * done / total);
      std::snprintf(line, sizeof line, "\r%-10s [%s%s] %3zu/%zu  best %s  ETA %.1f s ", label.c_str(),
                    std::string(static_cast<std::size_t>(filled), '#').c_str(),
                    std::string(static_cast<std::size_t>(width - filled), '.').c_str(), it.iteration,
                    p.total_iterations, fitness, eta);
      progress << line << (it.iteration == p.total_iterations ? "\n" : "") << std::flush;
    } else {
      // A log gets at most about 100 lines a run (CMA-ES has 250 generations), the last always.
      const std::size_t every = (p.total_iterations + 99) / 100;
      if (it.iteration % every != 0 && it.iteration != 1 && it.iteration != p.total_iterations) return;
      std::snprintf(line, sizeof line, "%s: iteration %zu/%zu, %zu evaluations, best %s, ETA %.1f s\n", label.c_str(),
                    it.iteration, p.total_iterations, it.evaluations, fitness, eta);
      progress << line << std::flush;
    }
  };

  std::vector<CaseResult> results;
  for (const std::vector<Scenario>& group : groups) {
    if (stop.stop_requested()) break;
    auto record = std::make_shared<const TuningRecord>(
        tuneUnderUncertainty(group, request, observer, stop));
    if (progress_is_terminal && record->result.status != OptimiserStatus::Completed) progress << '\n';
    for (Scenario s : group) {
      s.setTunable(record->best);  // each case keeps its own FOPID memory in a joint tuning
      results.emplace_back(runCase(s), record);
    }
  }
  return results;
}

namespace {

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string reportTable(const std::vector<CaseResult>& results) {
  std::string out;
  std::vector<std::pair<std::string, std::size_t>> columns = {
      {"case", 28},  {"controller", 16}, {"status", 20},  {"MSE x", 12},      {"MSE y", 12},
      {"MSE theta", 12}, {"paper x", 12}, {"paper y", 12}, {"paper theta", 11}};
  // With the drives' limits on (docs/model.md §10) the fraction of samples in saturation follows.
  const bool limited = std::any_of(results.begin(), results.end(),
                                   [](const CaseResult& r) { return r.scenario.plant.actuator.has_value(); });
  // The paper's columns only when some case has the paper's MSE (a user's path has none).
  const bool paper = std::any_of(results.begin(), results.end(),
                                 [](const CaseResult& r) { return r.scenario.paper_mse.has_value(); });
  if (!paper) columns.resize(columns.size() - 3);
  if (limited) {
    columns.back().second = 12;
    columns.emplace_back("saturated", 9);
  }
  for (const auto& [title, width] : columns) out += padded(title, width);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  out += '\n';
  for (const CaseResult& r : results) {
    const bool ok = r.summary.status == RunStatus::Ok;
    const TrackingMetrics& m = r.summary.metrics;
    std::string status = statusName(r.summary.status);
    if (!ok) {
      char buf[32];
      std::snprintf(buf, sizeof buf, " at %.2f s", r.summary.diverged_at_s.value_or(0.0));
      status += buf;
    }
    const auto& p = r.scenario.paper_mse;
    std::vector<std::string> cells = {
        r.scenario.name,
        r.scenario.controllerName(),
        status,
        ok ? formatScientific(m.mse_x) : "-",
        ok ? formatScientific(m.mse_y) : "-",
        ok ? formatScientific(m.mse_theta) : "-"};
    if (paper)
      for (const double v : {p ? p->x : 0.0, p ? p->y : 0.0, p ? p->theta : 0.0}) cells.push_back(p ? formatScientific(v) : "-");
    if (limited) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * r.summary.saturationFraction());
      cells.push_back(r.scenario.plant.actuator ? buf : "-");
    }
    for (std::size_t i = 0; i < cells.size(); ++i) out += padded(cells[i], columns[i].second);
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += '\n';
  }
  if (!paper) out += "(no paper MSE columns: the paper reports its six cases only)\n";
  return out;
}

void writeOutputs(const fs::path& out_dir, const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<std::pair<std::string, std::string>> named;
  named.reserve(files.size());
  for (const auto& [path, content] : files) named.emplace_back(path.filename().string(), content);
  writeOutputFolder(out_dir, named);
}

std::vector<ComparisonCase> compareControllers(const std::vector<Scenario>& scenarios,
                                               const std::vector<std::string>& controllers, const TuningRequest* tune,
                                               std::ostream& progress, bool progress_is_terminal, std::stop_token stop) {
  std::vector<ComparisonCase> cases;
  for (const Scenario& base : scenarios) {
    ComparisonCase c{base.name, {}};
    for (const std::string& controller : controllers) {
      if (stop.stop_requested()) break;
      Scenario s = base;
      s.controller = builtinRegistry().controller(controller, "--compare");
      s.name = base.name + "-" + controller;
      s.validate();
      if (tune != nullptr) {
        std::vector<CaseResult> tuned = tuneCases({s}, *tune, progress, progress_is_terminal, stop);
        if (tuned.empty()) break;
        c.runs.push_back(std::move(tuned.front()));
      } else {
        c.runs.push_back(runCase(s));
      }
    }
    if (c.runs.size() == controllers.size()) cases.push_back(std::move(c));
  }
  return cases;
}

int writeComparisonReport(const std::vector<ComparisonCase>& cases, const fs::path& out_dir, const std::string& version,
                          std::ostream& table, const std::vector<ExtraFile>& figures,
                          const std::vector<std::vector<std::string>>& figure_names) {
  std::vector<std::pair<fs::path, std::string>> files;
  int code = 0;
  for (const ComparisonCase& c : cases)
    for (const CaseResult& r : c.runs) {
      files.emplace_back(out_dir / (r.scenario.name + ".csv"), runCsv(r.log, r.scenario.plant.any()));
      if (r.tuning) files.emplace_back(out_dir / (r.tuning->label + "-pso.csv"), psoHistoryCsv(*r.tuning));
      if (r.summary.status != RunStatus::Ok) code = 1;
    }
  for (const ExtraFile& e : figures) files.emplace_back(out_dir / e.name, e.content);
  files.emplace_back(out_dir / "compare.csv", comparisonCsv(cases, version));
  files.emplace_back(out_dir / "compare.md", comparisonMarkdown(cases, version, figure_names));
  files.emplace_back(out_dir / "compare.json", comparisonJson(cases, version).dump(2) + "\n");
  writeOutputs(out_dir, files);
  // The table: per case and channel, each controller's MSE and the first's improvement over it.
  for (const ComparisonCase& c : cases) {
    std::vector<CaseResult> runs = c.runs;
    table << c.name << '\n' << reportTable(runs);
  }
  table << "wrote " << (out_dir / "compare.md").string() << ", compare.json, compare.csv and " << files.size() - 3
        << " more files\n";
  return code;
}

int writeHeadlessReport(const std::vector<CaseResult>& results, const fs::path& out_dir, const std::string& version,
                        std::ostream& table, const std::vector<ExtraFile>& extra, const ReportFigures& figures) {
  // Everything is computed before the first file is written; each file is written atomically.
  std::vector<std::pair<fs::path, std::string>> files;
  for (const CaseResult& r : results) files.emplace_back(out_dir / (r.scenario.name + ".csv"), runCsv(r.log, r.scenario.plant.any()));
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& t = results[i].tuning;
    if (t && (i == 0 || results[i - 1].tuning != t))
      files.emplace_back(out_dir / (t->label + "-pso.csv"), psoHistoryCsv(*t));
  }
  std::size_t csv_count = files.size();
  for (const ExtraFile& e : extra) files.emplace_back(out_dir / e.name, e.content);
  files.emplace_back(out_dir / "report.csv", reportCsv(results, version));
  files.emplace_back(out_dir / "report.md", reportMarkdown(results, version, figures));
  files.emplace_back(out_dir / "report.json", reportJson(results, version).dump(2) + "\n");
  writeOutputs(out_dir, files);

  // The extra files are figures, and for --monte-carlo and --robust their reports and CSVs.
  std::size_t figure_count = 0;
  std::string others;
  for (const ExtraFile& e : extra) {
    const std::string ext = fs::path(e.name).extension().string();
    if (ext == ".png" || ext == ".svg" || ext == ".pdf")
      ++figure_count;
    else if (ext == ".csv")
      ++csv_count;
    else
      others += e.name + ", ";
  }
  table << reportTable(results);
  table << "wrote " << (out_dir / "report.json").string() << ", report.md, report.csv, " << others << csv_count
        << " CSV file" << (csv_count == 1 ? "" : "s") << " and " << figure_count << " figure"
        << (figure_count == 1 ? "" : "s") << '\n';
  for (const CaseResult& r : results)
    if (r.summary.status != RunStatus::Ok) return 1;
  return 0;
}

}  // namespace wmr
