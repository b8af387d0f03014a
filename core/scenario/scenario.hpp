#pragma once
// A scenario: everything needed to reproduce one run (robot, reference, initial state, timing,
// controller and gains), plus the MSE the paper reports for it, when known.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller_params.hpp"
#include "control/fractional.hpp"
#include "control/gains.hpp"
#include "model/plant_settings.hpp"
#include "model/robot_dynamics.hpp"
#include "model/robot_params.hpp"
#include "scenario/registry.hpp"
#include "sim/simulation_settings.hpp"
#include "trajectory/trajectory_type.hpp"
#include "uncertainty/uncertainty.hpp"

namespace wmr {

/// The paper's six case studies (docs/model.md §3), in its order; shipped as share/scenarios/NAME.json.
inline constexpr std::array<std::string_view, 6> kPaperCases = {"circle-1",   "circle-2", "infinity-1",
                                                                "infinity-2", "line-1",   "line-2"};


/// Initial robot state; the paper's cases start at rest (docs/model.md §3).
struct InitialState {
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  double v_mps = 0.0, omega_radps = 0.0;
  PlantState toPlantState() const;
};

/// Values per channel x, y, θ (e.g. the paper's MSE).
struct ChannelValues {
  double x = 0.0, y = 0.0, theta = 0.0;
  /// By channel: 0 x, 1 y, 2 θ (the order every table lists them in).
  double operator[](std::size_t channel) const { return channel == 0 ? x : channel == 1 ? y : theta; }
};

struct Scenario {
  std::string name;
  std::string description;
  RobotParams robot;   ///< the nominal robot: the controller's model, and the plant's unless plant.robot
  PlantSettings plant;  ///< how the simulated robot differs from the ideal one (docs/model.md §10)
  TrajectorySpec trajectory = TrajectorySpec::defaults(builtinRegistry().trajectories().front());
  InitialState initial;
  SimulationSettings simulation;
  std::shared_ptr<const ControllerType> controller = builtinRegistry().controllers().front();
  Gains gains;
  FractionalParams fractional;  ///< fopid only: λ, μ and the Grünwald-Letnikov memory
  std::optional<ChannelValues> paper_mse;
  std::optional<ChannelValues> target_mse;  ///< what --objective target aims at (default: paper_mse)
  /// The settings not known exactly, and how populations of them are drawn (docs/model.md §11);
  /// a run of the scenario itself is the nominal one and ignores it.
  std::optional<UncertaintySettings> uncertainty;

  const std::string& controllerName() const { return controller->name; }
  ControllerParams params() const { return {gains, fractional}; }
  void setParams(const ControllerParams& p) {
    gains = p.gains;
    fractional = p.fractional;
  }
  /// The tunable parameters of p (kParameters: the gains, λ and μ) on this scenario, its own
  /// settings kept: the FOPID's memory is the scenario's, never tuned nor taken from another case.
  /// What the window's gains, the all-cases table, --gains and a tuning's best gains put on a case.
  void setTunable(const ControllerParams& p) {
    gains = p.gains;
    fractional.lambda = p.fractional.lambda;
    fractional.mu = p.fractional.mu;
  }
  /// This case with the controller and the tunable parameters of `tuned` (setTunable: its own
  /// settings kept): what another case runs when one case's gains are tried on it (the window's
  /// All cases view, a joint tuning in the window).
  Scenario withTuningOf(const Scenario& tuned) const {
    Scenario s = *this;
    s.controller = tuned.controller;
    s.setTunable(tuned.params());
    return s;
  }

  /// Checks every part (throws std::invalid_argument naming the field).
  void validate() const;
};

/// The effects of a plant that are on, in the order of docs/model.md §10: "model error", "friction",
/// "disturbance", "actuator limits", "sensing"; empty for the paper's ideal robot.
std::vector<std::string> plantEffectNames(const PlantSettings& plant);
/// One line of the plant's settings for reports, e.g. "friction b 0.0001 N·m·s/rad, c 0.002 N·m,
/// ε 0.01 rad/s; actuator limits τ_max 0.2 N·m, φ̇₀ 30 rad/s; seed 1"; "" when ideal.
std::string plantSettingsText(const PlantSettings& plant);

}  // namespace wmr
