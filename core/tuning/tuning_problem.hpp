#pragma once
// The paper's tuning problem (section 4): choose the controller gains that minimise an objective
// over one or several scenarios. It binds gains ↔ a point of the optimiser, for the gains
// selected by a mask (the rest stay at the base gains).
//
// Objectives (docs/model.md §5, tuning/objectives.hpp), each plus effort_weight × control effort:
//   itae (the paper's), mse (MSE_x + MSE_y + MSE_θ), iae, ise, and
//   target: max over channels c ∈ {x, y, θ} of MSE_c / target_c — "beat these numbers", with the
//   targets from the scenario (target_mse, else the paper's MSE). A target below the floor that
//   the initial error alone sets, e_c(0)²/(N + 1), is unreachable: that channel is left out of the
//   target ratios and reported. It is still held down: it enters the maximum as MSE_c / hold_c,
//   where hold_c is that channel's MSE under the base gains (or max(target_c, 2 floor_c) if the
//   base gains diverge), so it improves in proportion with the others instead of drifting up.
// Joint tuning: the sum of the per-case scores.
// A diverged run scores kDivergedScore + (duration − diverged_at): below every finite score, and
// better the longer it survived, so the swarm has a slope to climb.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/controller_params.hpp"
#include "control/gains.hpp"
#include "scenario/case_run.hpp"
#include "scenario/scenario.hpp"
#include "optim/problem.hpp"
#include "tuning/objectives.hpp"
#include "tuning/robust.hpp"
#include "sim/simulator.hpp"

namespace wmr {

/// The score of a diverged run is this plus the time it had left [s]; finite scores stay far below.
inline constexpr double kDivergedScore = 1e12;

/// Search bounds per parameter, in kParameters order (Kp … k4, λ, μ); the defaults are the table's.
struct GainBounds {
  using Values = std::array<double, ControllerParams::kCount>;
  Values lower = column(&ParameterSpec::search_lower);
  Values upper = column(&ParameterSpec::search_upper);
  /// Throws naming "bounds.<name>": Kp…Kd lower >= 0, k1…k4 lower > 0, λ and μ within (0, 2),
  /// lower < upper, finite.
  void validate() const;
  bool operator==(const GainBounds&) const = default;

 private:
  static constexpr Values column(double ParameterSpec::*field) {
    Values v{};
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = kParameters[i].*field;
    return v;
  }
};

struct TuningOptions {
  /// Which parameters are tuned, among those the controller reads (its registry entry).
  ParameterMask mask{true, true, true, true, true, true, true, true, true};
  GainBounds bounds;
  std::string objective = objectives().front().name;  ///< a name of objectives()
  double effort_weight = 0.0;  ///< weight on Σ(τ_r² + τ_l²) T0
  bool seed_with_start_gains = true;  ///< put the base gains into the initial swarm
  RobustOptions robust;  ///< on: each case scored on K sampled robots (tuning/robust.hpp)
  void validate() const;
  bool operator==(const TuningOptions&) const = default;
};

class TuningProblem final : public Problem {
 public:
  /// The base parameters (and those not tuned) are the first scenario's; only the parameters its
  /// controller reads are tuned. Throws
  /// std::invalid_argument for invalid options, or for --objective target on a scenario with
  /// neither target_mse nor paper_mse. With options.robust on, populations[k] holds case k's
  /// sampled robots (study/population.hpp builds them), scored for every evaluation; the targets
  /// and floors stay the nominal scenario's.
  TuningProblem(std::vector<Scenario> scenarios, const TuningOptions& options,
                const std::vector<std::vector<Scenario>>& populations = {});

  std::size_t dimension() const override { return indices_.size(); }
  Bounds bounds() const override;
  double fitness(std::span<const double> x) const override;
  double infeasibleFrom() const override { return kDivergedScore; }

  ControllerParams paramsFor(std::span<const double> x) const;
  Point pointFor(const ControllerParams& params) const;
  const ControllerParams& baseParams() const { return base_; }
  const std::vector<std::size_t>& tunedIndices() const { return indices_; }
  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  const TuningOptions& options() const { return options_; }
  /// For the target objective: per case; empty otherwise.
  const std::vector<TargetChannels>& targets() const { return targets_; }

  /// The score of one case's run under this problem's objective.
  double caseScore(std::size_t case_index, const RunSummary& run) const;
  /// Robust: the sampled robots case k is scored on (the same for every evaluation).
  std::size_t sampleCount(std::size_t case_index) const { return samples_.empty() ? 0 : samples_[case_index].size(); }

 private:
  std::vector<Scenario> scenarios_;
  std::vector<CaseAssembly> cases_;  ///< one per scenario: its model and reference, built once
  std::vector<std::vector<CaseAssembly>> samples_;  ///< robust: per scenario, its sampled robots
  TuningOptions options_;
  const ObjectiveType* objective_ = nullptr;  ///< an entry of objectives()
  ControllerParams base_;
  std::vector<std::size_t> indices_;
  std::vector<TargetChannels> targets_;
};

/// A fitness as text: "1.2345e-02", or "diverged" for a diverged run's score (never the number).
std::string fitnessText(double fitness);

/// The objective value of a finished run, as every report computes it (docs/model.md §5).
double objectiveScore(const ObjectiveType& objective, const RunSummary& run, double duration_s, double effort_weight,
                      const TargetChannels* target);

}  // namespace wmr
