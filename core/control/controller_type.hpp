#pragma once
// A controller type as the registry (scenario/registry.hpp) knows it, described once: its name
// and one-line description (the CLI's help and the window's list), the parameters it reads (the
// window greys out the others, tuning searches only these), whether it reads the fractional group
// (λ, μ and the memory: written in scenario files and reports), and its factory. Each controller's
// files define its entry beside its class; adding a controller is that plus one registration line.

#include <functional>
#include <memory>
#include <string>

#include "control/controller.hpp"
#include "control/controller_params.hpp"

namespace wmr {

struct ControllerType {
  std::string name;         ///< "paper-pid": the key in files, flags and reports
  std::string description;  ///< one line
  ParameterMask reads{};    ///< which of kParameters change its run
  bool fractional = false;  ///< reads ControllerParams::fractional (λ, μ, memory)
  /// Builds the controller; throws std::invalid_argument naming the bad parameter.
  std::function<std::unique_ptr<Controller>(const ControllerParams&, const RobotDynamics&)> make;
};

/// A mask from parameter names; WMR_DEMAND on an unknown name (a programming error).
ParameterMask parameterMask(std::initializer_list<std::string_view> names);

}  // namespace wmr
