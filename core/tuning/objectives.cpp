#include "tuning/objectives.hpp"

#include <algorithm>

#include "common/value_check.hpp"

namespace wmr {

namespace {

std::vector<ObjectiveType> builtinObjectives() {
  return {
      {"itae", "the paper's objective, Σ t_k (|e_x| + |e_y| + |e3|) T0", false,
       [](const TrackingMetrics& m, const TargetChannels*) { return m.itae; }},
      {"mse", "MSE x + MSE y + MSE θ", false, [](const TrackingMetrics& m, const TargetChannels*) { return m.mseSum(); }},
      {"iae", "Σ (|e_x| + |e_y| + |e3|) T0", false, [](const TrackingMetrics& m, const TargetChannels*) { return m.iae; }},
      {"ise", "Σ (e_x² + e_y² + e3²) T0", false, [](const TrackingMetrics& m, const TargetChannels*) { return m.ise; }},
      // Beat these numbers: the largest of MSE_c / target_c, a channel whose target lies below its
      // floor entering as MSE_c / hold_c instead (docs/model.md §5).
      {"target", "beat the scenario's target_mse (else the paper's MSE) on every channel", true,
       [](const TrackingMetrics& m, const TargetChannels* t) {
         const std::array<double, 3> mse = {m.mse_x, m.mse_y, m.mse_theta};
         const std::array<double, 3> goal = {t->target.x, t->target.y, t->target.theta};
         const std::array<double, 3> hold = {t->hold.x, t->hold.y, t->hold.theta};
         double score = 0.0;
         for (std::size_t c = 0; c < 3; ++c) score = std::max(score, mse[c] / (t->included[c] ? goal[c] : hold[c]));
         return score;
       }},
  };
}

}  // namespace

const std::vector<ObjectiveType>& objectives() {
  static const std::vector<ObjectiveType> all = builtinObjectives();  // immutable after initialisation
  return all;
}

std::string objectiveNames() {
  std::vector<std::string> names;
  for (const ObjectiveType& o : objectives()) names.push_back(o.name);
  return alternatives(names);
}

const ObjectiveType& objectiveNamed(std::string_view name, std::string_view field) {
  for (const ObjectiveType& o : objectives())
    if (o.name == name) return o;
  throwInvalid(field, objectiveNames(), "'" + std::string(name) + "'");
}

}  // namespace wmr
