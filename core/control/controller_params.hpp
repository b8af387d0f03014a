#pragma once
// Every tunable parameter of a controller by index and name: the seven gains in the paper's order,
// then the FOPID's orders λ and μ (used by "fopid" only).

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "control/fractional.hpp"
#include "control/gains.hpp"

namespace wmr {

struct ControllerParams {
  Gains gains;
  FractionalParams fractional;

  static constexpr std::size_t kCount = Gains::kCount + 2;
  static constexpr std::size_t kLambda = Gains::kCount, kMu = Gains::kCount + 1;
  static constexpr std::array<std::string_view, kCount> kNames = {"Kp", "Ki", "Kd", "k1", "k2", "k3", "k4", "lambda", "mu"};

  double get(std::size_t i) const { return i < Gains::kCount ? gains[i] : i == kLambda ? fractional.lambda : fractional.mu; }
  void set(std::size_t i, double value) {
    if (i < Gains::kCount)
      gains[i] = value;
    else if (i == kLambda)
      fractional.lambda = value;
    else
      fractional.mu = value;
  }
  static std::optional<std::size_t> indexOf(std::string_view name) {
    for (std::size_t i = 0; i < kCount; ++i)
      if (kNames[i] == name) return i;
    return std::nullopt;
  }
  bool operator==(const ControllerParams&) const = default;
};

/// The parameters a controller reads (the others do not change its run): paper-pid all seven
/// gains, fopid those and λ, μ, velocity-pid Kp Ki Kd k1 k2 k3, computed-torque k1…k4,
/// kinematic k1 k2 k3.
inline std::array<bool, ControllerParams::kCount> parametersUsedBy(std::string_view controller) {
  if (controller == "fopid") return {true, true, true, true, true, true, true, true, true};
  if (controller == "velocity-pid") return {true, true, true, true, true, true, false, false, false};
  if (controller == "computed-torque") return {false, false, false, true, true, true, true, false, false};
  if (controller == "kinematic") return {false, false, false, true, true, true, false, false, false};
  return {true, true, true, true, true, true, true, false, false};  // paper-pid
}

}  // namespace wmr
