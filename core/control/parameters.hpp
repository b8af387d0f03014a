#pragma once
// Every tunable controller parameter, described once: its name in files, flags and reports, its
// label and unit, what it does (with the paper's equation, docs/model.md §4 and §6), its default,
// the PSO's default search bounds, its slider scale and the rule a valid value obeys. The CLI's
// help, the window's sliders and spin boxes, the scenario and session files, the reports and the
// tuning bounds all read this table. Which of them a controller reads is in its registry entry
// (control/controller_type.hpp).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "common/value_check.hpp"

namespace wmr {

enum class ScaleKind { Linear, Log };

struct ParameterSpec {
  std::string_view name;         ///< "Kp": the key in files and flags
  std::string_view label;        ///< as the window shows it ("λ" for lambda)
  std::string_view unit;         ///< SI unit, "-" for none
  std::string_view description;  ///< one line, with the paper's equation
  double default_value;
  double search_lower, search_upper;  ///< the PSO's default box; also the slider's range
  ScaleKind slider;                   ///< Log where the range spans two decades or more
  ValueRule rule;
};

/// The seven gains in the paper's order (section 4), then the FOPID's orders λ and μ. The
/// default gains are our choice (docs/model.md §4): all six paper cases stay ok with them.
inline constexpr std::array<ParameterSpec, 9> kParameters = {{
    {"Kp", "Kp", "-", "PID proportional gain on ē = u1, eq. (35)", 1.0, 0.1, 10.0, ScaleKind::Log,
     ValueRule::NonNegative},
    {"Ki", "Ki", "1/s", "PID integral gain on ē = u1, eq. (35)", 0.0, 0.0, 5.0, ScaleKind::Linear,
     ValueRule::NonNegative},
    {"Kd", "Kd", "s", "PID derivative gain on ē = u1, eq. (35)", 0.0, 0.0, 0.5, ScaleKind::Linear,
     ValueRule::NonNegative},
    {"k1", "k1", "1/s", "backstepping gain on e1 (longitudinal error), eq. (22)", 0.3, 0.01, 5.0, ScaleKind::Log,
     ValueRule::Positive},
    {"k2", "k2", "1/m²", "backstepping gain on e2 (lateral error), eq. (22)", 5.0, 0.1, 100.0, ScaleKind::Log,
     ValueRule::Positive},
    {"k3", "k3", "1/m", "backstepping gain on sin e3 (heading error), eq. (22)", 5.0, 0.1, 50.0, ScaleKind::Log,
     ValueRule::Positive},
    {"k4", "k4", "1/s", "velocity-error gain K2 = diag(k4, k4), eq. (23-24)", 5.0, 0.1, 50.0, ScaleKind::Log,
     ValueRule::Positive},
    {"lambda", "λ", "-", "order of the FOPID's integral D^(−λ), docs/model.md §6", 1.0, 0.2, 1.8, ScaleKind::Linear,
     ValueRule::FractionalOrder},
    {"mu", "μ", "-", "order of the FOPID's derivative D^(μ), docs/model.md §6", 1.0, 0.2, 1.8, ScaleKind::Linear,
     ValueRule::FractionalOrder},
}};

/// Index of a parameter by name (case-sensitive), or nullopt.
constexpr std::optional<std::size_t> parameterIndex(std::string_view name) {
  for (std::size_t i = 0; i < kParameters.size(); ++i)
    if (kParameters[i].name == name) return i;
  return std::nullopt;
}

/// "Kp, Ki, Kd, k1, k2, k3, k4, lambda, mu" (with this separator): for messages that list the names.
std::string parameterNameList(std::string_view separator = ", ");

}  // namespace wmr
