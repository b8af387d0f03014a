#include "tuning/tuning_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/backstepping_law.hpp"
#include "control/controller.hpp"
#include "common/demand.hpp"
#include "common/value_check.hpp"

namespace wmr {

void GainBounds::validate() const {
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i) {
    const std::string field = "bounds." + std::string(kParameters[i].name);
    const ValueRule rule = kParameters[i].rule;
    if (rule == ValueRule::NonNegative)
      requireNonNegative(field + " lower", lower[i]);
    else
      requirePositive(field + " lower", lower[i]);
    requireFinite(field + " upper", upper[i]);
    if (rule == ValueRule::FractionalOrder && !(upper[i] < 2.0))
      throwInvalid(field + " upper", "a number < 2 (a fractional order lies in (0, 2))", formatNumber(upper[i]));
    if (!(lower[i] < upper[i]))
      throwInvalid(field, "lower < upper", formatNumber(lower[i]) + ":" + formatNumber(upper[i]));
  }
}

void TuningOptions::validate() const {
  bounds.validate();
  if (std::none_of(mask.begin(), mask.end(), [](bool b) { return b; }))
    throwInvalid("tune-gains", "at least one gain to tune", "none");
  requireNonNegative("effort_weight", effort_weight);
  robust.validate();
  (void)objectiveNamed(objective, "objective");
}

double objectiveScore(const ObjectiveType& objective, const RunSummary& run, double duration_s, double effort_weight,
                      const TargetChannels* target) {
  if (run.status != RunStatus::Ok) return kDivergedScore + std::max(0.0, duration_s - run.diverged_at_s.value_or(0.0));
  WMR_DEMAND(objective.needs_targets == (target != nullptr));
  return objective.score(run.metrics, target) + effort_weight * run.metrics.control_effort;
}

TuningProblem::TuningProblem(std::vector<Scenario> scenarios, const TuningOptions& options,
                             const std::vector<std::vector<Scenario>>& populations)
    : scenarios_(std::move(scenarios)), options_(options) {
  if (scenarios_.empty()) throw std::invalid_argument("tuning: expected at least one scenario, got none");
  options_.validate();
  base_ = {scenarios_.front().gains, scenarios_.front().fractional};
  // Only what the controller reads is searched: a gain it ignores would only dilute the swarm.
  WMR_DEMAND(scenarios_.front().controller != nullptr);
  const ParameterMask& used = scenarios_.front().controller->reads;
  for (std::size_t i = 0; i < ControllerParams::kCount; ++i)
    if (options_.mask[i] && used[i]) indices_.push_back(i);
  if (indices_.empty()) throwInvalid("tune-gains", "at least one parameter of the controller", "none");
  for (const Scenario& s : scenarios_) cases_.emplace_back(s);
  if (options_.robust.on()) {
    if (populations.size() != scenarios_.size())
      throw std::invalid_argument("robust: expected sampled robots for each of the " + std::to_string(scenarios_.size()) +
                                  " cases, got " + std::to_string(populations.size()));
    for (std::size_t k = 0; k < populations.size(); ++k) {
      if (populations[k].empty()) throw std::invalid_argument(scenarios_[k].name + ": robust: no sampled robots");
      samples_.emplace_back();
      for (const Scenario& s : populations[k]) samples_.back().emplace_back(s);
    }
  }
  objective_ = &objectiveNamed(options_.objective, "objective");
  if (!objective_->needs_targets) return;

  for (std::size_t k = 0; k < scenarios_.size(); ++k) {
    const Scenario& s = scenarios_[k];
    if (!s.target_mse && !s.paper_mse)
      throw std::invalid_argument(s.name + ": objective target needs target_mse (or paper_mse) in the scenario");
    TargetChannels t;
    t.target = s.target_mse ? *s.target_mse : *s.paper_mse;
    const ReferenceSample ref = cases_[k].trajectory().at(0.0);
    const double samples = static_cast<double>(s.simulation.sampleCount() + 1);
    const double ex = ref.x - s.initial.x_m, ey = ref.y - s.initial.y_m;
    const double eth = wrapAngle(ref.theta - s.initial.theta_rad);
    t.floor = {ex * ex / samples, ey * ey / samples, eth * eth / samples};
    t.included = {t.target.x >= t.floor.x, t.target.y >= t.floor.y, t.target.theta >= t.floor.theta};
    const RunSummary base_run = cases_[k].run(base_);
    const bool base_ok = base_run.status == RunStatus::Ok;
    const auto hold = [&](double base_mse, double target, double floor) {
      return base_ok && base_mse > 0.0 ? base_mse : std::max(target, 2.0 * floor);
    };
    t.hold = {hold(base_run.metrics.mse_x, t.target.x, t.floor.x), hold(base_run.metrics.mse_y, t.target.y, t.floor.y),
              hold(base_run.metrics.mse_theta, t.target.theta, t.floor.theta)};
    targets_.push_back(t);
  }
}

Bounds TuningProblem::bounds() const {
  Bounds b;
  for (const std::size_t i : indices_) {
    b.lower.push_back(options_.bounds.lower[i]);
    b.upper.push_back(options_.bounds.upper[i]);
  }
  return b;
}

ControllerParams TuningProblem::paramsFor(std::span<const double> x) const {
  if (x.size() != indices_.size())
    throw std::invalid_argument("tuning point: expected " + std::to_string(indices_.size()) + " values, got " +
                                std::to_string(x.size()));
  ControllerParams p = base_;
  for (std::size_t j = 0; j < indices_.size(); ++j) p.set(indices_[j], x[j]);
  return p;
}

Point TuningProblem::pointFor(const ControllerParams& params) const {
  Point p;
  for (const std::size_t i : indices_) p.push_back(params.get(i));
  return p;
}

double TuningProblem::caseScore(std::size_t k, const RunSummary& run) const {
  return objectiveScore(*objective_, run, scenarios_[k].simulation.duration_s, options_.effort_weight,
                        targets_.empty() ? nullptr : &targets_[k]);
}

double TuningProblem::fitness(std::span<const double> x) const {
  const ControllerParams g = paramsFor(x);
  double total = 0.0;
  if (samples_.empty()) {
    for (std::size_t k = 0; k < scenarios_.size(); ++k) total += caseScore(k, cases_[k].run(g));
    return total;
  }
  std::vector<double> scores;
  for (std::size_t k = 0; k < scenarios_.size(); ++k) {
    scores.clear();
    for (const CaseAssembly& sample : samples_[k]) scores.push_back(caseScore(k, sample.run(g)));
    total += aggregateScores(options_.robust, scores);
  }
  return total;
}

std::string fitnessText(double fitness) { return fitness < kDivergedScore ? formatScientific(fitness) : "diverged"; }

}  // namespace wmr
