#pragma once
// Robust tuning's objective (docs/model.md §11): a case is scored on K sampled robots, the same K
// for every evaluation of a run (common random numbers), and its K scores become one by the mean,
// the worst, or a tail mean (CVaR at level α: the mean of the worst ⌈(1 − α) K⌉ scores). A sample
// that diverges makes the evaluation rank as diverged: kDivergedScore plus the mean over the K
// samples of the time each had left (0 for one that finished), so fewer and later divergences rank
// better, as for a single run.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace wmr {

enum class RobustMode { Nominal, Mean, Worst, Cvar };

struct RobustOptions {
  RobustMode mode = RobustMode::Nominal;  ///< Nominal: the scenario's own robot, no samples
  double level = 0.9;                     ///< Cvar: α ∈ [0, 1)
  std::size_t samples = 16;               ///< K, 1 … kMaxRobustSamples
  bool on() const { return mode != RobustMode::Nominal; }
  /// Names "robust" and "samples".
  void validate() const;
  bool operator==(const RobustOptions&) const = default;
};

inline constexpr std::size_t kMaxRobustSamples = 1024;

/// "nominal", "mean", "worst", "cvar:0.9".
std::string robustText(const RobustOptions& options);
/// Reads robustText's forms into mode and level; throws naming `field`.
void parseRobust(std::string_view text, std::string_view field, RobustOptions& options);

/// The K scores of one case (each a run's score, kDivergedScore + time left when diverged) as one.
double aggregateScores(const RobustOptions& options, std::span<const double> scores);

}  // namespace wmr
