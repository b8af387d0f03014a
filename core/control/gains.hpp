#pragma once
// The seven tuned parameters, in the paper's order (section 4): Kp, Ki, Kd, k1, k2, k3, k4.

#include <array>
#include <optional>
#include <string_view>

namespace wmr {

struct Gains {
  double Kp = 1.0;   ///< PID proportional gain [-]
  double Ki = 0.0;   ///< PID integral gain [1/s]
  double Kd = 0.0;   ///< PID derivative gain [s]
  double k1 = 0.3;   ///< backstepping gain on e1 [1/s], eq. (22)
  double k2 = 5.0;   ///< backstepping gain on e2 [1/m²], eq. (22)
  double k3 = 5.0;   ///< backstepping gain on sin e3 [1/m], eq. (22)
  double k4 = 5.0;   ///< velocity-error gain K2 = diag(k4, k4) [1/s], eq. (23-24)

  static constexpr std::size_t kCount = 7;
  static constexpr std::array<std::string_view, kCount> kNames = {"Kp", "Ki", "Kd", "k1", "k2", "k3", "k4"};

  double& operator[](std::size_t i);
  double operator[](std::size_t i) const;
  /// Index of a gain by its name ("Kp" … "k4", case-sensitive), or nullopt.
  static std::optional<std::size_t> indexOf(std::string_view name);

  /// Kp, Ki, Kd finite and >= 0; k1 … k4 finite and > 0 (eq. 22 and the Lyapunov function
  /// V* = ½(e1² + e2²) + (1 − cos e3)/k2 need them positive). Throws naming "<prefix>.<name>".
  void validate(std::string_view prefix = "gains") const;

  bool operator==(const Gains&) const = default;
};

}  // namespace wmr
