#pragma once
// The sampled-data loop of docs/model.md §7: at t_k = k T0 the controller reads the state (the
// true one, or a measured one, §10) and computes τ_k (or V_c for the kinematic baseline), which is
// held over [t_k, t_k+1) (from t_k + delay, §10) while the plant is integrated; samples k = 0 … N
// are logged and scored on the true state.

#include <cstddef>
#include <memory>
#include <optional>
#include <atomic>
#include <stop_token>

#include "control/controller.hpp"
#include "model/plant.hpp"
#include "sim/tracking_metrics.hpp"
#include "sim/run_log.hpp"
#include "sim/simulation_settings.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

enum class RunStatus { Ok, Diverged };

struct RunSummary {
  RunStatus status = RunStatus::Ok;
  std::optional<double> diverged_at_s;  ///< t_k of the sample that failed the checks [s]
  std::size_t samples = 0;              ///< samples scored (and logged)
  TrackingMetrics metrics;              ///< meaningful only when status == Ok
  std::size_t rhs_evaluations = 0;      ///< plant right-hand-side calls, for benchmarks
  bool cancelled = false;               ///< stopped by a stop request: incomplete, never to be shown
  std::size_t saturated_samples = 0;    ///< samples whose command the drive's limits clamped
  /// The fraction of the scored samples in saturation, 0 … 1 (docs/model.md §10).
  double saturationFraction() const {
    return samples == 0 ? 0.0 : static_cast<double>(saturated_samples) / static_cast<double>(samples);
  }
};

/// Immutable once built: run() is const and may be called from several threads at once, each
/// run owning its controller memory and log.
class Simulator {
 public:
  /// The trajectory and controller must outlive the simulator. Validates the settings. The plant is
  /// the ideal one of the controller's own model.
  Simulator(const Trajectory& trajectory, const Controller& controller, const SimulationSettings& settings);
  /// The same on a plant of its own (docs/model.md §10), which must outlive the simulator too.
  Simulator(const Trajectory& trajectory, const Controller& controller, const SimulationSettings& settings,
            const Plant& plant);

  /// Simulates from the initial state. If log is given it is cleared, reserved for all N + 1
  /// samples up front (no allocation while stepping) and filled. A stop request ends the run
  /// within 256 samples (16 on a plant with friction) with `cancelled` set (the GUI drops a run a newer one has made outdated).
  /// `samples_done`, when given, is set to the samples done as often as the stop request is
  /// looked at (a window's progress bar).
  RunSummary run(const PlantState& initial, RunLog* log = nullptr, std::stop_token stop = {},
                 std::atomic<std::size_t>* samples_done = nullptr) const;

  const SimulationSettings& settings() const { return settings_; }

 private:
  const Trajectory& trajectory_;
  const Controller& controller_;
  SimulationSettings settings_;
  std::shared_ptr<const Plant> owned_plant_;  // the ideal plant of the first constructor
  const Plant* plant_;
};

}  // namespace wmr
