#include "tuning/robust.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <vector>

#include "common/demand.hpp"
#include "common/value_check.hpp"
#include "tuning/tuning_problem.hpp"

namespace wmr {

void RobustOptions::validate() const {
  if (mode == RobustMode::Cvar && !(level >= 0.0 && level < 1.0))
    throwInvalid("robust", "cvar:LEVEL with 0 ≤ LEVEL < 1", "cvar:" + formatNumber(level));
  if (samples < 1 || samples > kMaxRobustSamples)
    throwInvalid("samples", "a whole number 1 … " + std::to_string(kMaxRobustSamples), std::to_string(samples));
}

std::string robustText(const RobustOptions& options) {
  switch (options.mode) {
    case RobustMode::Nominal: return "nominal";
    case RobustMode::Mean: return "mean";
    case RobustMode::Worst: return "worst";
    case RobustMode::Cvar: return "cvar:" + formatNumber(options.level);
  }
  return "nominal";
}

void parseRobust(std::string_view text, std::string_view field, RobustOptions& options) {
  const std::string t(text);
  if (t == "nominal" || t == "mean" || t == "worst") {
    options.mode = t == "nominal" ? RobustMode::Nominal : t == "mean" ? RobustMode::Mean : RobustMode::Worst;
    return;
  }
  if (t.rfind("cvar:", 0) == 0) {
    const std::string number = t.substr(5);
    char* end = nullptr;
    const double level = std::strtod(number.c_str(), &end);
    if (!number.empty() && end == number.c_str() + number.size() && level >= 0.0 && level < 1.0) {
      options.mode = RobustMode::Cvar;
      options.level = level;
      return;
    }
  }
  throwInvalid(field, "nominal, mean, worst or cvar:LEVEL (0 ≤ LEVEL < 1, e.g. cvar:0.9)", "'" + t + "'");
}

double aggregateScores(const RobustOptions& options, std::span<const double> scores) {
  WMR_DEMAND(!scores.empty());
  const double k = static_cast<double>(scores.size());
  if (std::any_of(scores.begin(), scores.end(), [](double s) { return s >= kDivergedScore; })) {
    double left = 0.0;
    for (const double s : scores)
      if (s >= kDivergedScore) left += s - kDivergedScore;
    return kDivergedScore + left / k;
  }
  switch (options.mode) {
    case RobustMode::Nominal:
    case RobustMode::Mean:
      return std::accumulate(scores.begin(), scores.end(), 0.0) / k;
    case RobustMode::Worst:
      return *std::max_element(scores.begin(), scores.end());
    case RobustMode::Cvar: {
      std::vector<double> sorted(scores.begin(), scores.end());
      std::sort(sorted.begin(), sorted.end(), std::greater<>());
      const auto tail = static_cast<std::size_t>(std::max(1.0, std::ceil((1.0 - options.level) * k - 1e-9)));
      return std::accumulate(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(tail), 0.0) /
             static_cast<double>(tail);
    }
  }
  return scores.front();
}

}  // namespace wmr
