#include "study/study_report.hpp"

#include <cmath>
#include <cstdio>

#include "common/value_check.hpp"
#include "io/report_io.hpp"
#include "io/scenario_io.hpp"
#include "tuning/tuning_problem.hpp"

namespace wmr {

namespace {

nlohmann::json distributionJson(const std::optional<ScoreDistribution>& d) {
  if (!d) return nullptr;
  return {{"mean", d->mean}, {"median", d->median}, {"p5", d->p5}, {"p95", d->p95}, {"worst", d->worst}};
}

nlohmann::json nominalJson(const RunSummary& run) {
  nlohmann::json j = {{"status", statusName(run.status)}};
  const bool ok = run.status == RunStatus::Ok;
  j["mse_x"] = ok ? nlohmann::json(run.metrics.mse_x) : nlohmann::json(nullptr);
  j["mse_y"] = ok ? nlohmann::json(run.metrics.mse_y) : nlohmann::json(nullptr);
  j["mse_theta"] = ok ? nlohmann::json(run.metrics.mse_theta) : nlohmann::json(nullptr);
  j["itae"] = ok ? nlohmann::json(run.metrics.itae) : nlohmann::json(nullptr);
  if (!ok) j["diverged_at_s"] = run.diverged_at_s.value_or(0.0);
  return j;
}

nlohmann::json caseJson(const MonteCarloCase& c) {
  const MonteCarloResult& r = c.result;
  nlohmann::json first = nlohmann::json::array();
  for (const std::size_t i : r.divergedSamples(5)) {
    nlohmann::json values;
    for (std::size_t k = 0; k < r.keys.size(); ++k) values[r.keys[k]] = r.values[i][k];
    first.push_back({{"sample", i}, {"diverged_at_s", r.runs[i].diverged_at_s.value_or(0.0)}, {"values", values}});
  }
  nlohmann::json uncertainty = c.scenario.uncertainty ? uncertaintyJson(*c.scenario.uncertainty) : nlohmann::json(nullptr);
  if (uncertainty.is_object()) {
    uncertainty["samples"] = r.size();  // as evaluated
    uncertainty["seed"] = c.seed;
  }
  return {{"name", c.scenario.name},
          {"controller", c.scenario.controllerName()},
          {"gains", gainsToJson(c.scenario.gains)},
          {"uncertainty", uncertainty},
          {"nominal", nominalJson(c.nominal)},
          {"samples", r.size()},
          {"diverged", r.diverged},
          {"divergence_rate", r.divergenceRate()},
          {"first_diverged", first},
          {"scores",
           {{"mse_x", distributionJson(r.mse_x)},
            {"mse_y", distributionJson(r.mse_y)},
            {"mse_theta", distributionJson(r.mse_theta)},
            {"itae", distributionJson(r.itae)},
            {"saturation_fraction", distributionJson(r.saturation)}}}};
}

std::string sci(double v) { return formatScientific(v); }
std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
  return text;
}
std::string cell(const std::optional<ScoreDistribution>& d, double ScoreDistribution::*field) {
  return d ? sci((*d).*field) : std::string("diverged");
}
std::string nominalCell(const RunSummary& run, double TrackingMetrics::*field) {
  return run.status == RunStatus::Ok ? sci(run.metrics.*field) : std::string("diverged");
}

std::string populationText(const MonteCarloCase& c) {
  std::string text = std::to_string(c.result.size()) + " robots";
  if (c.scenario.uncertainty)
    text += " (" + std::string(samplingName(c.scenario.uncertainty->sampling)) + ", seed " + std::to_string(c.seed) + ")";
  return text;
}

std::string parametersList(const Scenario& s) {
  std::string md;
  if (!s.uncertainty) return md;
  for (const UncertainParameter& p : s.uncertainty->parameters) {
    const Distribution& d = p.distribution;
    md += "- `" + p.key + "`: ";
    switch (d.kind) {
      case Distribution::Kind::Uniform: md += "uniform on [" + formatNumber(*d.lower) + ", " + formatNumber(*d.upper) + "]"; break;
      case Distribution::Kind::Relative: md += "nominal ± " + formatNumber(100.0 * d.fraction) + " % (uniform)"; break;
      case Distribution::Kind::Normal:
        md += "normal, σ " + formatNumber(d.sigma) + (d.mean ? ", mean " + formatNumber(*d.mean) : ", mean the nominal value");
        if (d.lower || d.upper)
          md += ", truncated to [" + (d.lower ? formatNumber(*d.lower) : std::string("−∞")) + ", " +
                (d.upper ? formatNumber(*d.upper) : std::string("∞")) + "]";
        break;
    }
    md += "\n";
  }
  return md;
}

}  // namespace

MonteCarloCase monteCarloCaseOf(const CaseRun& nominal, std::shared_ptr<const RunLog> log, MonteCarloResult result,
                                std::uint64_t seed) {
  MonteCarloCase c;
  c.scenario = nominal.scenario;
  c.nominal = nominal.summary;
  c.log = std::move(log);
  c.result = std::move(result);
  c.seed = seed;
  return c;
}

std::string monteCarloCsv(const MonteCarloResult& r) {
  std::string out = "sample";
  for (const std::string& k : r.keys) out += "," + k;
  out += ",status,diverged_at_s,mse_x,mse_y,mse_theta,itae,saturation\n";
  for (std::size_t i = 0; i < r.size(); ++i) {
    out += std::to_string(i);
    for (const double v : r.values[i]) out += "," + formatNumber(v);
    const RunSummary& run = r.runs[i];
    const bool ok = run.status == RunStatus::Ok;
    out += "," + statusName(run.status) + "," + (ok ? std::string() : formatNumber(run.diverged_at_s.value_or(0.0)));
    if (ok)
      out += "," + formatNumber(run.metrics.mse_x) + "," + formatNumber(run.metrics.mse_y) + "," +
             formatNumber(run.metrics.mse_theta) + "," + formatNumber(run.metrics.itae) + "," +
             formatNumber(run.saturationFraction());
    else
      out += ",,,,,";
    out += "\n";
  }
  return out;
}

nlohmann::json monteCarloJson(const std::vector<MonteCarloCase>& cases, const std::string& version) {
  nlohmann::json list = nlohmann::json::array();
  for (const MonteCarloCase& c : cases) list.push_back(caseJson(c));
  return {{"program", "wmr-tuner"}, {"version", version}, {"kind", "monte-carlo"}, {"cases", list}};
}

std::string monteCarloMarkdown(const std::vector<MonteCarloCase>& cases, const std::string& version,
                               const std::vector<std::vector<std::string>>& figures) {
  std::string md = "# WMR Tuner Monte Carlo report\n\nwmr-tuner " + version +
                   ". Each case's gains on robots sampled from its uncertainty (docs/model.md §11). The scores' "
                   "percentiles are over the runs that did not diverge; the bands are p5–p95 of those still running.\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const MonteCarloCase& c = cases[i];
    const MonteCarloResult& r = c.result;
    md += "\n## " + c.scenario.name + "\n\n" + c.scenario.controllerName() + ", " + gainsText(c.scenario.gains) + "; " +
          populationText(c) + ".\n\nUncertain settings:\n\n" + parametersList(c.scenario) + "\n";
    md += "Diverged: **" + std::to_string(r.diverged) + " of " + std::to_string(r.size()) + "** (" +
          percent(r.divergenceRate()) + ").\n\n";
    md += "| score | nominal robot | mean | median | p5 | p95 | worst |\n|---|---|---|---|---|---|---|\n";
    const std::pair<const char*, std::pair<const std::optional<ScoreDistribution>*, double TrackingMetrics::*>> rows[] = {
        {"MSE x [m²]", {&r.mse_x, &TrackingMetrics::mse_x}},
        {"MSE y [m²]", {&r.mse_y, &TrackingMetrics::mse_y}},
        {"MSE θ [rad²]", {&r.mse_theta, &TrackingMetrics::mse_theta}},
        {"ITAE", {&r.itae, &TrackingMetrics::itae}}};
    for (const auto& [label, row] : rows)
      md += std::string("| ") + label + " | " + nominalCell(c.nominal, row.second) + " | " + cell(*row.first, &ScoreDistribution::mean) +
            " | " + cell(*row.first, &ScoreDistribution::median) + " | " + cell(*row.first, &ScoreDistribution::p5) + " | " +
            cell(*row.first, &ScoreDistribution::p95) + " | " + cell(*row.first, &ScoreDistribution::worst) + " |\n";
    if (r.saturation && r.saturation->worst > 0.0)
      md += "| in saturation | " + percent(c.nominal.saturationFraction()) + " | " + percent(r.saturation->mean) + " | " +
            percent(r.saturation->median) + " | " + percent(r.saturation->p5) + " | " + percent(r.saturation->p95) +
            " | " + percent(r.saturation->worst) + " |\n";
    const auto first = r.divergedSamples(5);
    if (!first.empty()) {
      md += "\nFirst diverged samples (all in " + c.scenario.name + "-mc.csv):\n\n";
      for (const std::size_t s : first)
        md += "- sample " + std::to_string(s) + " at t = " + formatNumber(r.runs[s].diverged_at_s.value_or(0.0)) + " s: " +
              [&] {
                std::string t;
                for (std::size_t k = 0; k < r.keys.size(); ++k)
                  t += (k ? ", " : "") + r.keys[k] + " = " + formatNumber(r.values[s][k]);
                return t;
              }() + "\n";
    }
    if (i < figures.size() && !figures[i].empty()) {
      md += "\n";
      for (const std::string& f : figures[i]) md += "![" + f + "](" + f + ")\n";
    }
  }
  return md;
}

std::string monteCarloTable(const std::vector<MonteCarloCase>& cases) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-14s %8s %9s  %-11s %-11s %-11s %-11s\n", "monte carlo", "samples", "diverged",
                "p95 MSE x", "p95 MSE y", "p95 MSE θ", "median ITAE");
  out += line;
  for (const MonteCarloCase& c : cases) {
    const MonteCarloResult& r = c.result;
    std::snprintf(line, sizeof line, "%-14s %8zu %9s  %-11s %-11s %-11s %-11s\n", c.scenario.name.c_str(), r.size(),
                  percent(r.divergenceRate()).c_str(), cell(r.mse_x, &ScoreDistribution::p95).c_str(),
                  cell(r.mse_y, &ScoreDistribution::p95).c_str(), cell(r.mse_theta, &ScoreDistribution::p95).c_str(),
                  cell(r.itae, &ScoreDistribution::median).c_str());
    out += line;
  }
  return out;
}

nlohmann::json robustJson(const std::vector<RobustValidation>& cases, const std::string& version) {
  nlohmann::json list = nlohmann::json::array();
  for (const RobustValidation& v : cases) {
    const auto side = [](const MonteCarloCase& c, const std::shared_ptr<const TuningRecord>& record) {
      nlohmann::json j = caseJson(c);
      if (record) j["tuning"] = tuningJson(*record);
      return j;
    };
    list.push_back({{"name", v.name}, {"nominal_tuned", side(v.nominal, v.nominal_record)},
                    {"robust_tuned", side(v.robust, v.robust_record)}});
  }
  return {{"program", "wmr-tuner"}, {"version", version}, {"kind", "robust"}, {"cases", list}};
}

std::string robustMarkdown(const std::vector<RobustValidation>& cases, const std::string& version) {
  std::string md = "# WMR Tuner robust tuning report\n\nwmr-tuner " + version +
                   ". Each case tuned twice with the same optimiser, budget and seed: on the nominal robot, and "
                   "against sampled robots (docs/model.md §11). Both gain sets are then simulated on the nominal robot "
                   "and on the same fresh population, drawn with another seed than the tuning's samples.\n";
  for (const RobustValidation& v : cases) {
    const MonteCarloCase& n = v.nominal;
    const MonteCarloCase& r = v.robust;
    md += "\n## " + v.name + "\n\n";
    if (v.robust_record)
      md += "Robust objective: " + robustText(v.robust_record->request.tuning.robust) + " over " +
            std::to_string(v.robust_record->request.tuning.robust.samples) + " sampled robots (" +
            v.robust_record->request.tuning.objective + "). Fresh population: " + populationText(r) + ".\n\n";
    if (r.result.size() < 1000)
      md += "Note: a fresh population of " + std::to_string(r.result.size()) +
            " robots; below 1 000 its p95 is itself uncertain (--validation-samples).\n\n";
    md += "| | nominal-tuned | robust-tuned |\n|---|---|---|\n";
    md += "| gains | " + gainsText(n.scenario.gains) + " | " + gainsText(r.scenario.gains) + " |\n";
    md += "| nominal robot: MSE x | " + nominalCell(n.nominal, &TrackingMetrics::mse_x) + " | " +
          nominalCell(r.nominal, &TrackingMetrics::mse_x) + " |\n";
    md += "| nominal robot: MSE y | " + nominalCell(n.nominal, &TrackingMetrics::mse_y) + " | " +
          nominalCell(r.nominal, &TrackingMetrics::mse_y) + " |\n";
    md += "| nominal robot: MSE θ | " + nominalCell(n.nominal, &TrackingMetrics::mse_theta) + " | " +
          nominalCell(r.nominal, &TrackingMetrics::mse_theta) + " |\n";
    md += "| fresh population: diverged | " + percent(n.result.divergenceRate()) + " | " + percent(r.result.divergenceRate()) + " |\n";
    md += "| fresh population: p95 MSE x | " + cell(n.result.mse_x, &ScoreDistribution::p95) + " | " +
          cell(r.result.mse_x, &ScoreDistribution::p95) + " |\n";
    md += "| fresh population: p95 MSE y | " + cell(n.result.mse_y, &ScoreDistribution::p95) + " | " +
          cell(r.result.mse_y, &ScoreDistribution::p95) + " |\n";
    md += "| fresh population: p95 MSE θ | " + cell(n.result.mse_theta, &ScoreDistribution::p95) + " | " +
          cell(r.result.mse_theta, &ScoreDistribution::p95) + " |\n";
    md += "| fresh population: median MSE θ | " + cell(n.result.mse_theta, &ScoreDistribution::median) + " | " +
          cell(r.result.mse_theta, &ScoreDistribution::median) + " |\n";
  }
  return md;
}

std::string robustTable(const std::vector<RobustValidation>& cases) {
  std::string out;
  char line[320];
  std::snprintf(line, sizeof line, "%-12s %-8s %9s  %-11s %-11s %-11s %-11s\n", "robust", "tuned", "diverged",
                "p95 MSE x", "p95 MSE y", "p95 MSE θ", "nominal θ");
  out += line;
  for (const RobustValidation& v : cases)
    for (const bool robust : {false, true}) {
      const MonteCarloCase& c = robust ? v.robust : v.nominal;
      std::snprintf(line, sizeof line, "%-12s %-8s %9s  %-11s %-11s %-11s %-11s\n", v.name.c_str(),
                    robust ? "robust" : "nominal", percent(c.result.divergenceRate()).c_str(),
                    cell(c.result.mse_x, &ScoreDistribution::p95).c_str(), cell(c.result.mse_y, &ScoreDistribution::p95).c_str(),
                    cell(c.result.mse_theta, &ScoreDistribution::p95).c_str(),
                    nominalCell(c.nominal, &TrackingMetrics::mse_theta).c_str());
      out += line;
    }
  return out;
}

}  // namespace wmr
