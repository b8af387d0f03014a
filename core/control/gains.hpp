#pragma once
// The seven tuned parameters, in the paper's order (section 4): Kp, Ki, Kd, k1, k2, k3, k4.

#include <cstddef>
#include <string_view>

#include "control/parameters.hpp"

namespace wmr {

struct Gains {
  // Units, meaning and defaults: kParameters (control/parameters.hpp), in this order.
  double Kp = kParameters[0].default_value;
  double Ki = kParameters[1].default_value;
  double Kd = kParameters[2].default_value;
  double k1 = kParameters[3].default_value;
  double k2 = kParameters[4].default_value;
  double k3 = kParameters[5].default_value;
  double k4 = kParameters[6].default_value;

  static constexpr std::size_t kCount = 7;

  double& operator[](std::size_t i);
  double operator[](std::size_t i) const;
  /// Each gain by its rule in kParameters: Kp, Ki, Kd finite and >= 0; k1 … k4 finite and > 0
  /// (eq. 22 and the Lyapunov function V* = ½(e1² + e2²) + (1 − cos e3)/k2 need them positive).
  /// Throws naming "<prefix>.<name>".
  void validate(std::string_view prefix = "gains") const;

  bool operator==(const Gains&) const = default;
};

}  // namespace wmr
