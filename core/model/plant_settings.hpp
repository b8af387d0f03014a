#pragma once
// How the simulated robot differs from the ideal one of the paper's tuning (docs/model.md §10).
// Every effect is off unless its part is present, so a scenario without `plant` is the paper's
// robot, bit for bit. Units are in the names; each check names "plant.<part>.<key>".

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/random.hpp"
#include "model/plant_effect.hpp"
#include "model/robot_params.hpp"

namespace wmr {

/// Friction torque of each wheel, F(q̇) of eq. (1) [N·m]:
/// τ_f(φ̇) = viscous · φ̇ + coulomb · tanh(φ̇ / smoothing), φ̇ the wheel's speed [rad/s].
struct FrictionParams {
  double viscous_Nms = 0.0;        ///< b [N·m·s/rad] ≥ 0
  double coulomb_Nm = 0.0;         ///< c [N·m] ≥ 0
  double smoothing_radps = 1e-5;   ///< ε [rad/s] > 0: the width of the tanh around φ̇ = 0 (§10 says why 1e-5)
  void validate(const std::string& path) const;
  bool operator==(const FrictionParams&) const = default;
};

/// One channel of the disturbance Sᵀτ_d of eq. (14): the sum of the parts present.
struct DisturbanceProfile {
  struct Step {
    double at_s = 0.0;   ///< from this time on [s] ≥ 0
    double value = 0.0;  ///< the added value
    bool operator==(const Step&) const = default;
  };
  struct Sine {
    double amplitude = 0.0;
    double frequency_hz = 0.0;  ///< ≥ 0
    double phase_rad = 0.0;
    bool operator==(const Sine&) const = default;
  };
  /// Gaussian values N(0, std²) at knots 1/(2 bandwidth) s apart, joined by weights on the unit
  /// circle so that every instant is N(0, std²) too; drawn from plant.seed, independent of the step.
  struct Noise {
    double std = 0.0;             ///< ≥ 0
    double bandwidth_hz = 1.0;    ///< > 0, ≤ kMaxNoiseBandwidthHz
    bool operator==(const Noise&) const = default;
  };
  double constant = 0.0;
  std::optional<Step> step;
  std::optional<Sine> sine;
  std::optional<Noise> noise;
  void validate(const std::string& path) const;
  bool operator==(const DisturbanceProfile&) const = default;
};

inline constexpr double kMaxNoiseBandwidthHz = 1000.0;
inline constexpr std::size_t kMaxNoiseKnots = 10'000'000;  ///< per channel and run (80 MB)
/// Knots a noise needs to cover [0, duration_s]: ⌈2 bandwidth duration⌉ + 2.
std::size_t noiseKnotCount(const DisturbanceProfile::Noise& noise, double duration_s);

/// Sᵀτ_d of eq. (14) per channel. As eq. (14) writes it on the left of M̄V̇ + V̄V + Sᵀτ_d = B̄τ, a
/// positive force pushes the robot backwards and a positive torque turns it clockwise.
struct DisturbanceParams {
  DisturbanceProfile force_N;    ///< along the heading [N]
  DisturbanceProfile torque_Nm;  ///< about the vertical [N·m]
  void validate(const std::string& path) const;
  bool operator==(const DisturbanceParams&) const = default;
};

/// A torque-controlled DC gear-motor drive per wheel: the torque is at most max_torque_Nm, and with
/// a no-load speed φ̇₀ the voltage limit and back-EMF give the envelope
/// −τ_max (1 + φ̇/φ̇₀) ≤ τ ≤ τ_max (1 − φ̇/φ̇₀) (docs/model.md §10).
struct ActuatorLimits {
  double max_torque_Nm = 0.0;                     ///< τ_max [N·m] > 0 (stall torque)
  std::optional<double> no_load_speed_radps;      ///< φ̇₀ [rad/s] > 0 at the wheel
  void validate(const std::string& path) const;
  bool operator==(const ActuatorLimits&) const = default;
};

/// What the controller reads: the true state plus seeded Gaussian noise, optionally wheel speeds from
/// quantised encoders, acting delay_s after the sample.
struct SensingParams {
  double noise_x_m = 0.0, noise_y_m = 0.0, noise_theta_rad = 0.0;  ///< standard deviations ≥ 0
  double noise_v_mps = 0.0, noise_omega_radps = 0.0;
  std::optional<double> encoder_counts_per_rev;  ///< counts per wheel revolution, a whole number ≥ 1
  double delay_s = 0.0;  ///< sample-to-actuation delay [s], 0 … T0
  void validate(const std::string& path) const;
  bool operator==(const SensingParams&) const = default;
};

inline constexpr double kMaxEncoderCounts = 1e9;

/// scenario.plant: each effect present is on.
struct PlantSettings {
  std::optional<RobotParams> robot;  ///< model error: the plant's own parameters (else the nominal)
  std::optional<FrictionParams> friction;
  std::optional<DisturbanceParams> disturbance;
  std::optional<ActuatorLimits> actuator;
  std::optional<SensingParams> sensing;
  /// The effects of modules (model/plant_effect.hpp), one of a type at most, in the file's order.
  std::vector<EffectSpec> effects;
  std::uint64_t seed = 1;  ///< of every random stream of the plant (disturbance and sensor noise)

  bool any() const { return robot || friction || disturbance || actuator || sensing || !effects.empty(); }
  /// The module effect of that type, or nullptr.
  const EffectSpec* effect(std::string_view name) const;
  EffectSpec* effect(std::string_view name);
  void validate() const;  ///< names "plant.…"
  /// Also the checks that need the run: the delay within T0, the noise knots within kMaxNoiseKnots.
  void validateFor(double duration_s, double sample_period_s) const;
  /// The levels the figures draw (EffectLine): the drives' ±τ_max, then each module effect's, for
  /// the plant's robot (`nominal` where it has none of its own).
  std::vector<EffectLine> lines(const RobotParams& nominal) const;
  bool operator==(const PlantSettings&) const = default;
};

}  // namespace wmr
