#pragma once
// A plant effect as a module (docs/model.md §10, "An effect as a module"): its numbers in a field
// table (the scenario file's plant.<name>.<key>, each with a default and a rule) and a term of the
// plant's right-hand side, registered by one line (Registry::add) as a controller or a path type
// is. The file's reader and writer, the parameter table (so --set, uncertainty and the window's
// edits address its numbers), the reports' effect list and Plant line, and the window's Plant dock
// (a group with a box per field) all go through the table, and the plant adds the term:
//
//   M̄ V̇ + V̄ V + Sᵀτ_d = B̄ (τ − τ_f + τ_e) + f_e
//
// with τ_e the effect's torque per wheel (added to the drive's) and f_e its force along the
// heading and torque about the vertical (forward and counter-clockwise positive). The term is
// integrated with the rest by RK4 (or RK45), so it must be smooth in the state and in time: a stiff
// or discontinuous effect (the Coulomb friction, a step, the drive's clamp, sensing at samples)
// needs the integration the built-in effects have, and is not a module.

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/value_check.hpp"
#include "model/robot_dynamics.hpp"
#include "model/robot_params.hpp"

namespace wmr {

/// What an effect adds at an instant (see above).
struct EffectTerm {
  Eigen::Vector2d wheel_torque_Nm = Eigen::Vector2d::Zero();  ///< τ_e: (right, left), added to the drive's
  Eigen::Vector2d body = Eigen::Vector2d::Zero();             ///< f_e: force [N], torque [N·m]
};

/// One effect of one case, built once with the case's plant (immutable: runs on many threads share it).
class PlantForce {
 public:
  virtual ~PlantForce() = default;
  /// At time t [s] and state s, whose wheel speeds (φ̇_r, φ̇_l) [rad/s] are given.
  virtual EffectTerm at(double t, const PlantState& s, const Eigen::Vector2d& wheel_speeds) const = 0;
};

/// A level of a signal of the run that an effect sets, which the figures draw over the run (the
/// window's and the exported ones) as a dotted line at value, and at −value where both_signs: the
/// drives' ±τ_max on the wheel torques, a module's bound. It widens the figure's axis only where
/// the signal comes within a quarter of it (far below, it would flatten the signal into a line).
struct EffectLine {
  enum class Signal { WheelTorques, Speed, YawRate };  ///< τ_r and τ_l [N·m], v [m/s], ω [rad/s]
  Signal signal = Signal::WheelTorques;
  std::string label;  ///< the legend's entry: "drive limit ±τ_max"
  double value = 0.0;
  bool both_signs = true;
  bool operator==(const EffectLine&) const = default;
};

struct PlantEffectType {
  /// Builds the term from the values in `fields` order (each checked by its rule) and the plant's robot.
  using Factory = std::function<std::unique_ptr<const PlantForce>(std::span<const double> values, const RobotParams& plant_robot)>;
  /// The levels the figures draw for the values (in `fields` order) and the plant's robot.
  using Lines = std::function<std::vector<EffectLine>(std::span<const double> values, const RobotParams& plant_robot)>;
  std::string name;         ///< "rolling_drag": the scenario file's plant.<name>
  std::string title;        ///< "rolling drag", as the Plant dock shows it
  std::string description;  ///< one line: the term's equation, for tooltips and docs
  std::vector<NumberField> fields;
  Factory make;
  Lines lines;  ///< optional: none drawn without
  /// The values (in `fields` order) of a realistic robot, which the window's Realistic button
  /// switches the effect on at (docs/real-robot.md); empty: the button leaves the effect as it is.
  std::vector<double> realistic;
};

/// A module effect as a plant holds it: its type and the values of its fields.
struct EffectSpec {
  std::shared_ptr<const PlantEffectType> type;
  std::vector<double> values;  ///< in type->fields order

  /// The type's defaults.
  static EffectSpec defaults(std::shared_ptr<const PlantEffectType> type);
  const std::string& name() const { return type->name; }
  /// Each value by its field's rule: throws std::invalid_argument naming "plant.<name>.<key>".
  void validate() const;
  bool operator==(const EffectSpec& other) const { return type->name == other.type->name && values == other.values; }
  /// The type's lines for these values (none where the type draws none).
  std::vector<EffectLine> lines(const RobotParams& plant_robot) const;
};

}  // namespace wmr
