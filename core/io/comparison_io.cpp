#include "io/comparison_io.hpp"

#include "tuning/optimisers.hpp"

#include <array>
#include <cstdio>

#include "common/value_check.hpp"

namespace wmr {

namespace {

constexpr std::array<const char*, 3> kChannels = {"x", "y", "theta"};

std::optional<double> mseOf(const CaseResult& r, std::size_t channel) {
  if (r.summary.status != RunStatus::Ok) return std::nullopt;
  const TrackingMetrics& m = r.summary.metrics;
  return channel == 0 ? m.mse_x : channel == 1 ? m.mse_y : m.mse_theta;
}

/// Improvement of `first` over `other` [%]: positive when first has the smaller MSE.
std::optional<double> improvement(const std::optional<double>& first, const std::optional<double>& other) {
  if (!first || !other || !(*other > 0)) return std::nullopt;
  return (*other - *first) / *other * 100.0;
}

std::string describeController(const CaseResult& r) {
  const Scenario& s = r.scenario;
  std::string text = s.controllerName() + " (" + gainsText(s.gains);
  if (s.controller->fractional)
    text += ", λ = " + formatNumber(s.fractional.lambda) + ", μ = " + formatNumber(s.fractional.mu) +
            "; Grünwald-Letnikov, memory " + std::to_string(s.fractional.memory) + " samples = " +
            formatNumber(static_cast<double>(s.fractional.memory) * s.simulation.sample_period_s) + " s at T0 = " +
            formatNumber(s.simulation.sample_period_s) + " s";
  text += ")";
  if (r.tuning)
    text += ", tuned: " + budgetText(r.tuning->request) + ", seed " +
            std::to_string(r.tuning->request.seed) + ", " + r.tuning->request.tuning.objective;
  return text;
}

std::string sci(const std::optional<double>& v) { return v ? formatScientific(*v) : "diverged"; }

std::string pct(const std::optional<double>& v) {
  if (!v) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f %%", *v);
  return buf;
}

}  // namespace

nlohmann::json comparisonJson(const std::vector<ComparisonCase>& cases, const std::string& version) {
  nlohmann::json out = {{"program", "wmr-tuner"}, {"version", version}, {"cases", nlohmann::json::array()}};
  for (const ComparisonCase& c : cases) {
    nlohmann::json entry = {{"name", c.name}, {"runs", nlohmann::json::array()}, {"channels", nlohmann::json::object()}};
    for (const CaseResult& r : c.runs) entry["runs"].push_back(caseReportJson(r));
    for (std::size_t ch = 0; ch < 3; ++ch) {
      nlohmann::json row = {{"mse", nlohmann::json::object()}, {"improvement_of_first_pct", nlohmann::json::object()}};
      const auto first = mseOf(c.runs.front(), ch);
      for (std::size_t i = 0; i < c.runs.size(); ++i) {
        const std::string& name = c.runs[i].scenario.controllerName();
        const auto m = mseOf(c.runs[i], ch);
        row["mse"][name] = m ? nlohmann::json(*m) : nlohmann::json();
        if (i > 0) {
          const auto imp = improvement(first, m);
          row["improvement_of_first_pct"][name] = imp ? nlohmann::json(*imp) : nlohmann::json();
        }
      }
      entry["channels"][kChannels[ch]] = row;
    }
    out["cases"].push_back(entry);
  }
  return out;
}

std::string comparisonMarkdown(const std::vector<ComparisonCase>& cases, const std::string& version,
                               const std::vector<std::vector<std::string>>& figures) {
  std::string md = "# Controller comparison\n\nProgram: wmr-tuner " + version +
                   ". MSE over the controller samples; improvement of the first controller over another = "
                   "(MSE_other − MSE_first) / MSE_other, positive when the first is better (the form of the "
                   "paper's Table 3).\n";
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const ComparisonCase& c = cases[k];
    const std::string& first = c.runs.front().scenario.controllerName();
    md += "\n## " + c.name + "\n\n| channel |";
    for (const CaseResult& r : c.runs) md += " MSE " + r.scenario.controllerName() + " |";
    for (std::size_t i = 1; i < c.runs.size(); ++i) md += " " + first + " vs " + c.runs[i].scenario.controllerName() + " |";
    md += "\n| --- |";
    for (std::size_t i = 0; i < 2 * c.runs.size() - 1; ++i) md += " --- |";
    md += "\n";
    const std::array<const char*, 3> names = {"x", "y", "θ"};
    for (std::size_t ch = 0; ch < 3; ++ch) {
      md += std::string("| ") + names[ch] + " |";
      for (const CaseResult& r : c.runs) md += " " + sci(mseOf(r, ch)) + " |";
      for (std::size_t i = 1; i < c.runs.size(); ++i)
        md += " " + pct(improvement(mseOf(c.runs.front(), ch), mseOf(c.runs[i], ch))) + " |";
      md += "\n";
    }
    md += "\n";
    for (const CaseResult& r : c.runs) {
      md += "- " + describeController(r);
      if (r.summary.status != RunStatus::Ok)
        md += " — **diverged** at " + formatNumber(r.summary.diverged_at_s.value_or(0.0)) + " s";
      md += "\n";
    }
    if (k < figures.size())
      for (const std::string& f : figures[k]) md += "\n![" + f + "](" + f + ")\n";
  }
  return md;
}

std::string comparisonCsv(const std::vector<ComparisonCase>& cases, const std::string& version) {
  std::string out = "case,channel,controller,status,mse,improvement_of_first_pct,tuned,lambda,mu,memory,version\n";
  for (const ComparisonCase& c : cases)
    for (std::size_t ch = 0; ch < 3; ++ch)
      for (std::size_t i = 0; i < c.runs.size(); ++i) {
        const CaseResult& r = c.runs[i];
        const auto m = mseOf(r, ch);
        const auto imp = i == 0 ? std::nullopt : improvement(mseOf(c.runs.front(), ch), m);
        const bool fopid = r.scenario.controller->fractional;
        out += c.name + "," + kChannels[ch] + "," + r.scenario.controllerName() + "," + statusName(r.summary.status) + "," +
               (m ? formatNumber(*m) : "") + "," + (imp ? formatNumber(*imp) : "") + "," + (r.tuning ? "yes" : "no") +
               "," + (fopid ? formatNumber(r.scenario.fractional.lambda) : "") + "," +
               (fopid ? formatNumber(r.scenario.fractional.mu) : "") + "," +
               (fopid ? std::to_string(r.scenario.fractional.memory) : "") + "," + version + "\n";
      }
  return out;
}

}  // namespace wmr
