#pragma once
// The tuning objectives (docs/model.md §5), one entry each: a name (the key in flags, sessions
// and reports), a one-line description (the CLI's help, the window's tooltip), whether it needs
// per-case targets, and the score of a finished, non-diverged run. A new objective is one entry
// in objectives(). Every score has effort_weight × control effort added by the tuning problem.

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario.hpp"
#include "sim/tracking_metrics.hpp"

namespace wmr {

/// The target objective's view of one case.
struct TargetChannels {
  ChannelValues target;
  ChannelValues floor;                             ///< e_c(0)² / (N + 1)
  std::array<bool, 3> included{true, true, true};  ///< false: target below its floor
  ChannelValues hold;                              ///< the divisor of a left-out channel
};

struct ObjectiveType {
  std::string name;         ///< "itae"
  std::string description;  ///< one line
  bool needs_targets = false;
  /// The score of an ok run; `target` is non-null exactly when needs_targets.
  std::function<double(const TrackingMetrics&, const TargetChannels* target)> score;
};

/// Every objective, the default (the paper's ITAE) first; immutable.
const std::vector<ObjectiveType>& objectives();
/// By name; throws std::invalid_argument "FIELD: expected itae, mse, …, got 'NAME'".
const ObjectiveType& objectiveNamed(std::string_view name, std::string_view field);
/// "itae, mse, iae, ise or target": for help texts and messages.
std::string objectiveNames();

}  // namespace wmr
