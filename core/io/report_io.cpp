#include "io/report_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "control/controller.hpp"
#include "io/scenario_io.hpp"
#include "io/tuning_request_io.hpp"
#include "tuning/optimisers.hpp"
#include "common/value_check.hpp"

namespace wmr {

std::string runCsv(const RunLog& log, bool plant_columns) {
  std::string out;
  const std::size_t columns = kSampleColumns.size() + (plant_columns ? kPlantColumns.size() : 0);
  out.reserve(32 + log.samples.size() * columns * 20);
  for (std::size_t i = 0; i < kSampleColumns.size(); ++i) {
    if (i) out += ',';
    out += kSampleColumns[i];
  }
  if (plant_columns)
    for (const std::string_view column : kPlantColumns) (out += ',') += column;
  out += '\n';
  for (const Sample& s : log.samples) {
    const auto values = sampleValues(s);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i) out += ',';
      out += formatNumber(values[i]);
    }
    if (plant_columns)
      for (const double v : plantValues(s)) (out += ',') += formatNumber(v);
    out += '\n';
  }
  return out;
}

namespace {

nlohmann::json channels(double x, double y, double theta) { return {{"x", x}, {"y", y}, {"theta", theta}}; }

}  // namespace

nlohmann::json caseReportJson(const CaseResult& r) {
  const Scenario& sc = r.scenario;
  const SimulationSettings& sim = sc.simulation;
  const bool ok = r.summary.status == RunStatus::Ok;
  const TrackingMetrics& m = r.summary.metrics;

  nlohmann::json j;
  j["name"] = sc.name;
  j["trajectory"] = sc.trajectory.typeName();
  j["controller"] = sc.controllerName();
  j["gains"] = gainsToJson(sc.gains);
  if (sc.controller->fractional)
    j["fractional"] = {{kParameters[ControllerParams::kLambda].name, sc.fractional.lambda},
                       {kParameters[ControllerParams::kMu].name, sc.fractional.mu},
                       {"method", "grunwald-letnikov"},
                       {"memory_samples", sc.fractional.memory},
                       {"memory_s", static_cast<double>(sc.fractional.memory) * sim.sample_period_s}};
  j["duration_s"] = sim.duration_s;
  j["sample_period_s"] = sim.sample_period_s;
  j["integrator"] = integratorName(sim.integrator);
  j["step_s"] = sim.integrator == Integrator::Rk4 ? sim.effectiveStep() : sim.step_s;
  if (sim.integrator == Integrator::Rk45) {
    j["rel_tol"] = sim.tolerance.rel;
    j["abs_tol"] = sim.tolerance.abs;
  }
  j["samples"] = r.summary.samples;
  j["status"] = statusName(r.summary.status);
  j["diverged_at_s"] = r.summary.diverged_at_s ? nlohmann::json(*r.summary.diverged_at_s) : nlohmann::json();
  if (ok) {
    j["mse"] = channels(m.mse_x, m.mse_y, m.mse_theta);
    j["max_abs_error"] = channels(m.max_error_x, m.max_error_y, m.max_error_theta);
    j["itae"] = m.itae;
    j["iae"] = m.iae;
    j["ise"] = m.ise;
    j["control_effort"] = std::isfinite(m.control_effort) ? nlohmann::json(m.control_effort) : nlohmann::json();
    // How hard the gains drive the robot: the largest |v|, |ω| and wheel |τ| of the logged samples.
    j["peak"] = {{"v_mps", m.peak_v}, {"omega_radps", m.peak_omega}, {"tau_nm", m.peak_tau}};
  } else {
    for (const char* key : {"mse", "max_abs_error", "itae", "iae", "ise", "control_effort", "peak"}) j[key] = nullptr;
  }
  if (sc.plant.any()) {
    // docs/model.md §10: which effects made these numbers (their settings are under "scenario").
    j["plant_effects"] = plantEffectNames(sc.plant);
    if (sc.plant.actuator) j["saturation_fraction"] = r.summary.saturationFraction();
  }
  j["paper_mse"] = sc.paper_mse ? channels(sc.paper_mse->x, sc.paper_mse->y, sc.paper_mse->theta) : nlohmann::json();
  if (r.tuning) j["tuning"] = tuningJson(*r.tuning);
  // Every setting that produced these numbers (robot, reference, start, timing, controller, the
  // gains as run), as a scenario file holds them: `--scenario` re-runs it as it stands.
  j["scenario"] = scenarioToJson(sc);
  return j;
}

namespace {

/// A fitness as reports show it: the number, or null for a diverged run's internal score.
nlohmann::json fitnessJson(double f) { return f < kDivergedScore ? nlohmann::json(f) : nlohmann::json(); }

std::string fitnessCell(double f) { return f < kDivergedScore ? formatNumber(f) : std::string(); }

}  // namespace

namespace {
bool fractionalTuned(const TuningRecord& t) {
  return std::any_of(t.tuned.begin(), t.tuned.end(), [](std::size_t i) { return i >= Gains::kCount; });
}
}  // namespace

nlohmann::json tuningJson(const TuningRecord& t) {
  const TuningOptions& to = t.request.tuning;
  nlohmann::json tuned = nlohmann::json::array();
  nlohmann::json bounds;
  for (const std::size_t i : t.tuned) {
    const std::string name(kParameters[i].name);
    tuned.push_back(name);
    bounds[name] = {to.bounds.lower[i], to.bounds.upper[i]};
  }
  nlohmann::json j = {
      {"label", t.label},
      {"scenarios", t.scenarios},
      {"joint", t.scenarios.size() > 1},
      {"optimiser", t.request.optimiser},
      {"preset", presetName(t.request.preset)},
      {"options", optimiserNamed(t.request.optimiser, "optimiser").uses_pso_options ? optimiserOptionsJson(t.request.pso) : nlohmann::json(resolvedOptions(t.request))},
      {"seed", t.request.seed},
      {"objective", to.objective},
      {"effort_weight", to.effort_weight},
      {"tuned_gains", tuned},
      {"bounds", bounds},
      {"start_gains", gainsToJson(t.start.gains)},
      {"status", statusName(t.result.status)},
      {"iterations_done", t.result.history.size()},
      {"evaluations", t.result.evaluations},
      {"failed_evaluations", t.result.failed_evaluations},
      {"wall_time_s", t.result.elapsed_s},
      {"best_fitness", fitnessJson(t.result.best_fitness)},
  };
  if (t.request.polish.on()) {  // with a polish only: reports of the paper's PSO stay as they were
    j["polish"] = t.request.polish.method;
    j["polish_share"] = t.request.polish.share;
    j["polish_step"] = t.request.polish.initial_step;
  }
  if (to.robust.on()) {  // robust tuning only: nominal reports stay as they were
    j["robust"] = robustText(to.robust);
    j["robust_samples"] = to.robust.samples;
  }
  if (!t.targets.empty()) {
    nlohmann::json targets = nlohmann::json::array();
    static constexpr std::array<const char*, 3> kChannels = {"x", "y", "theta"};
    for (std::size_t k = 0; k < t.targets.size(); ++k) {
      const TargetChannels& c = t.targets[k];
      nlohmann::json left_out = nlohmann::json::array();
      const std::array<double, 3> floor = {c.floor.x, c.floor.y, c.floor.theta};
      const std::array<double, 3> target = {c.target.x, c.target.y, c.target.theta};
      for (std::size_t ch = 0; ch < 3; ++ch)
        if (!c.included[ch]) left_out.push_back({{"channel", kChannels[ch]}, {"target", target[ch]}, {"floor", floor[ch]}});
      targets.push_back({{"case", t.scenarios[k]},
                         {"target_mse", channels(c.target.x, c.target.y, c.target.theta)},
                         {"floor_mse", channels(c.floor.x, c.floor.y, c.floor.theta)},
                         {"hold_mse", channels(c.hold.x, c.hold.y, c.hold.theta)},
                         {"left_out", left_out}});
    }
    j["targets"] = targets;
  }
  if (fractionalTuned(t))
    j["start_fractional"] = {{kParameters[ControllerParams::kLambda].name, t.start.fractional.lambda},
                             {kParameters[ControllerParams::kMu].name, t.start.fractional.mu}};
  if (!t.result.failure_log.empty()) j["failures"] = t.result.failure_log;
  return j;
}

std::string psoHistoryCsv(const TuningRecord& t) {
  // The seven gains always; λ and μ too when they were tuned (fopid).
  const std::size_t columns = fractionalTuned(t) ? ControllerParams::kCount : Gains::kCount;
  std::string out = "iteration,evaluations,best_fitness,mean_fitness,diversity";
  for (std::size_t i = 0; i < columns; ++i) {
    out += ',';
    out += kParameters[i].name;
  }
  out += '\n';
  for (std::size_t k = 0; k < t.result.history.size(); ++k) {
    const OptimiserIteration& it = t.result.history[k];
    out += std::to_string(it.iteration) + ',' + std::to_string(it.evaluations) + ',' +
           fitnessCell(it.global_best_fitness) + ',' + (it.mean_fitness ? fitnessCell(*it.mean_fitness) : "") + ',' +
           formatNumber(it.diversity);
    const ControllerParams& p = t.best_history.at(k);
    for (std::size_t i = 0; i < columns; ++i) out += ',' + formatNumber(p.get(i));
    out += '\n';
  }
  return out;
}

std::string parametersText(const ControllerParams& p, const ParameterMask& which) {
  std::string out;
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    if (!which[i]) continue;
    if (!out.empty()) out += ", ";
    out += std::string(kParameters[i].name) + " = " + formatNumber(p.get(i));
  }
  return out;
}

std::string gainsText(const Gains& g) {
  ParameterMask gains{};
  std::fill_n(gains.begin(), Gains::kCount, true);
  return parametersText({g, {}}, gains);
}

nlohmann::json reportJson(const std::vector<CaseResult>& results, const std::string& version) {
  nlohmann::json cases = nlohmann::json::array();
  for (const CaseResult& r : results) cases.push_back(caseReportJson(r));
  return {{"program", "wmr-tuner"}, {"version", version}, {"cases", cases}};
}

namespace {

std::string sci(double v) { return formatScientific(v); }

/// (paper − ours) / paper in %: positive when ours is smaller (better).
std::string improvement(double ours, double paper) {
  if (!(paper > 0)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%", (paper - ours) / paper * 100.0);
  return buf;
}

}  // namespace

std::string reportMarkdown(const std::vector<CaseResult>& results, const std::string& version,
                           const ReportFigures& figures) {
  std::string md = "# WMR Tuner report\n\nProgram: wmr-tuner " + version +
                   ". MSE over the controller samples k = 0 … N (docs/model.md §5, §7); improvement = "
                   "(paper − ours) / paper, positive when ours is smaller.\n";
  std::size_t convergence_index = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CaseResult& r = results[i];
    const Scenario& sc = r.scenario;
    const SimulationSettings& sim = sc.simulation;
    const bool ok = r.summary.status == RunStatus::Ok;
    const TrackingMetrics& m = r.summary.metrics;
    md += "\n## " + sc.name + "\n\n";
    if (!sc.description.empty()) md += sc.description + "\n\n";
    if (ok) {
      md += "Status: ok.\n\n";
    } else {
      md += "Status: **diverged** at t = " + formatNumber(r.summary.diverged_at_s.value_or(0.0)) +
            " s; no scores are reported.\n\n";
    }
    const std::array<const char*, 3> names = {"x", "y", "θ"};
    const std::array<double, 3> ours = {m.mse_x, m.mse_y, m.mse_theta};
    if (sc.paper_mse) {
      md += "| channel | our MSE | paper's MSE | improvement |\n| --- | --- | --- | --- |\n";
      for (std::size_t c = 0; c < 3; ++c) {
        const double paper = (*sc.paper_mse)[c];
        md += std::string("| ") + names[c] + " | " + (ok ? sci(ours[c]) : "diverged") + " | " + sci(paper) + " | " +
              (ok ? improvement(ours[c], paper) : "–") + " |\n";
      }
    } else {
      // A user's path, or a case of the paper's shapes with other numbers: nothing to compare with.
      md += "| channel | our MSE |\n| --- | --- |\n";
      for (std::size_t c = 0; c < 3; ++c)
        md += std::string("| ") + names[c] + " | " + (ok ? sci(ours[c]) : "diverged") + " |\n";
      md += "\nNo paper MSE: the paper reports its six cases only, and this is not one of them.\n";
    }
    // A score beyond a double (the control effort of a robot of 1e300 kg) is said, never "inf".
    const auto score = [](double v) { return std::isfinite(v) ? sci(v) : std::string("overflow (beyond a double)"); };
    if (ok) md += "\nITAE " + score(m.itae) + ", IAE " + score(m.iae) + ", ISE " + score(m.ise) + ", control effort " +
                  score(m.control_effort) + " N²·m²·s.\n";
    if (ok) md += "\nPeaks over the samples: |v| " + formatSignificant(m.peak_v) + " m/s, |ω| " + formatSignificant(m.peak_omega) +
                  " rad/s, wheel |τ| " + formatSignificant(m.peak_tau) + " N·m.\n";
    if (!r.reference_beyond_drive.empty())
      md += "\nThe reference asks more than the drive's no-load wheel speed at " +
            std::to_string(r.reference_beyond_drive.size()) + " of its " + std::to_string(sim.sampleCount() + 1) +
            " sample times (docs/model.md §13): no gains can track it there.\n";
    if (sc.plant.any()) {
      md += "\nPlant: " + plantSettingsText(sc.plant) + ".";
      if (sc.plant.actuator)
        md += " In saturation " + formatNumber(std::round(r.summary.saturationFraction() * 10000) / 100) +
              " % of the samples" + (ok ? "" : " (until it diverged)") + ".";
      md += "\n";
    }
    md += "\nSettings: trajectory " + sc.trajectory.typeName() + ", controller " + sc.controllerName() + ", gains " +
          gainsText(sc.gains) + "; duration " + formatNumber(sim.duration_s) + " s, T0 " +
          formatNumber(sim.sample_period_s) + " s, integrator " + integratorName(sim.integrator) + ", step " +
          formatNumber(sim.integrator == Integrator::Rk4 ? sim.effectiveStep() : sim.step_s) + " s.\n";
    if (r.tuning && (i == 0 || results[i - 1].tuning != r.tuning)) {
      const TuningRecord& t = *r.tuning;
      md += "\nTuning (" + t.label + (t.scenarios.size() > 1 ? ", joint over " + std::to_string(t.scenarios.size()) + " cases" : "") +
            "): " + settingsText(t.request) + ", seed " +
            std::to_string(t.request.seed) + ", objective " + t.request.tuning.objective +
            (t.request.tuning.robust.on() ? " (" + robustText(t.request.tuning.robust) + " over " +
                                                std::to_string(t.request.tuning.robust.samples) + " sampled robots)"
                                          : std::string()) +
            "; " + std::to_string(t.result.evaluations) + " evaluations in " +
            formatNumber(std::round(t.result.elapsed_s * 1000) / 1000) + " s, status " + statusName(t.result.status) +
            ", best fitness " + fitnessText(t.result.best_fitness) +
            "; start gains " + gainsText(t.start.gains) + ".\n";
      if (convergence_index < figures.convergence.size())
        md += "\n![PSO convergence](" + figures.convergence[convergence_index++] + ")\n";
    }
    if (i < figures.per_case.size() && !figures.per_case[i].empty()) {
      md += "\n";
      for (const std::string& f : figures.per_case[i]) md += "![" + f + "](" + f + ")\n";
    }
  }
  return md;
}

std::string reportCsv(const std::vector<CaseResult>& results, const std::string& version) {
  // Two columns more when a case ran on a plant with effects (docs/model.md §10).
  const bool plant_columns =
      std::any_of(results.begin(), results.end(), [](const CaseResult& r) { return r.scenario.plant.any(); });
  std::string out =
      "case,trajectory,controller,status,diverged_at_s,mse_x,mse_y,mse_theta,paper_mse_x,paper_mse_y,paper_mse_theta,"
      "itae,iae,ise,control_effort,peak_v_mps,peak_omega_radps,peak_tau_nm,Kp,Ki,Kd,k1,k2,k3,k4,duration_s,sample_period_s,"
      "integrator,step_s,tuned,preset,"
      "particles,iterations,seed,objective,";
  out += plant_columns ? "plant_effects,saturation_fraction,version\n" : "version\n";
  for (const CaseResult& r : results) {
    const Scenario& sc = r.scenario;
    const SimulationSettings& sim = sc.simulation;
    const bool ok = r.summary.status == RunStatus::Ok;
    const TrackingMetrics& m = r.summary.metrics;
    const auto score = [&](double v) { return ok && std::isfinite(v) ? formatNumber(v) : std::string(); };
    const auto paper = [&](double v) { return sc.paper_mse ? formatNumber(v) : std::string(); };
    std::vector<std::string> cells = {sc.name, sc.trajectory.typeName(), sc.controllerName(), statusName(r.summary.status),
                                      r.summary.diverged_at_s ? formatNumber(*r.summary.diverged_at_s) : "",
                                      score(m.mse_x), score(m.mse_y), score(m.mse_theta),
                                      paper(sc.paper_mse ? sc.paper_mse->x : 0), paper(sc.paper_mse ? sc.paper_mse->y : 0),
                                      paper(sc.paper_mse ? sc.paper_mse->theta : 0), score(m.itae), score(m.iae),
                                      score(m.ise), score(m.control_effort), score(m.peak_v), score(m.peak_omega),
                                      score(m.peak_tau)};
    for (std::size_t i = 0; i < Gains::kCount; ++i) cells.push_back(formatNumber(sc.gains[i]));
    cells.push_back(formatNumber(sim.duration_s));
    cells.push_back(formatNumber(sim.sample_period_s));
    cells.push_back(integratorName(sim.integrator));
    cells.push_back(formatNumber(sim.integrator == Integrator::Rk4 ? sim.effectiveStep() : sim.step_s));
    if (r.tuning) {
      cells.insert(cells.end(), {"yes", presetName(r.tuning->request.preset), std::to_string(r.tuning->request.pso.particles),
                                 std::to_string(r.tuning->request.pso.iterations), std::to_string(r.tuning->request.seed),
                                 r.tuning->request.tuning.objective});
    } else {
      cells.insert(cells.end(), {"no", "", "", "", "", ""});
    }
    if (plant_columns) {
      std::string names;
      for (const std::string& e : plantEffectNames(sc.plant)) names += (names.empty() ? "" : ";") + e;
      cells.push_back(names);
      cells.push_back(sc.plant.actuator ? formatNumber(r.summary.saturationFraction()) : "");
    }
    cells.push_back(version);
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += '\n';
  }
  return out;
}

}  // namespace wmr
