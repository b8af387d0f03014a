#include "headless_report.hpp"

#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "control/controller.hpp"
#include "sim/simulator.hpp"

namespace wmr {

namespace fs = std::filesystem;

void applyOverrides(Scenario& s, const RunOverrides& o) {
  if (o.controller) s.controller = *o.controller;
  for (const auto& [index, value] : o.gains) s.gains[index] = value;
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

CaseResult simulateCase(const Scenario& scenario) {
  CaseResult result;
  result.scenario = scenario;
  const RobotDynamics model(scenario.robot);
  const auto trajectory = makeTrajectory(scenario.trajectory);
  const auto controller = makeController(scenario.controller, scenario.gains, model);
  const Simulator simulator(*trajectory, *controller, scenario.simulation);
  result.summary = simulator.run(scenario.initial.toPlantState(), &result.log);
  return result;
}

namespace {

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", v);
  return buf;
}

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string reportTable(const std::vector<CaseResult>& results) {
  std::string out;
  const std::vector<std::pair<std::string, std::size_t>> columns = {
      {"case", 12},  {"controller", 16}, {"status", 20},  {"MSE x", 12},      {"MSE y", 12},
      {"MSE theta", 12}, {"paper x", 12}, {"paper y", 12}, {"paper theta", 11}};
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
    const std::vector<std::string> cells = {
        r.scenario.name,
        r.scenario.controller,
        status,
        ok ? sci(m.mse_x) : "-",
        ok ? sci(m.mse_y) : "-",
        ok ? sci(m.mse_theta) : "-",
        p ? sci(p->x) : "-",
        p ? sci(p->y) : "-",
        p ? sci(p->theta) : "-"};
    for (std::size_t i = 0; i < cells.size(); ++i) out += padded(cells[i], columns[i].second);
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += '\n';
  }
  return out;
}

int writeHeadlessReport(const std::vector<CaseResult>& results, const fs::path& out_dir, const std::string& version,
                        std::ostream& table) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir))
    throw std::runtime_error("--out: cannot create the folder '" + out_dir.string() + "' (" +
                             (ec ? ec.message() : std::string("not a folder")) + ")");
  // Everything is computed before the first file is written; each file is written atomically.
  std::vector<std::pair<fs::path, std::string>> files;
  for (const CaseResult& r : results) files.emplace_back(out_dir / (r.scenario.name + ".csv"), runCsv(r.log));
  files.emplace_back(out_dir / "report.json", reportJson(results, version).dump(2) + "\n");
  for (const auto& [path, content] : files) writeFileAtomic(path, content);

  table << reportTable(results);
  table << "wrote " << (out_dir / "report.json").string() << " and " << results.size() << " CSV file"
        << (results.size() == 1 ? "" : "s") << '\n';
  for (const CaseResult& r : results)
    if (r.summary.status != RunStatus::Ok) return 1;
  return 0;
}

}  // namespace wmr
