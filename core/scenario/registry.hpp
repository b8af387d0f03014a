#pragma once
// The registry: every controller type, trajectory type and module plant effect the program knows,
// one entry each (control/controller_type.hpp, trajectory/trajectory_type.hpp,
// model/plant_effect.hpp). Scenario files, the command
// line, the window's lists and forms, reports and comparisons find them here, so a new controller
// or shape is its own source file plus one line in Registry::builtin(). A registry is a value: a
// test (or a plug-in) copies the built-in one, adds its own entries and hands it to the reader of
// scenario files; a scenario then carries its types with it, so simulation and reports need no
// registry at all.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller_type.hpp"
#include "model/plant_effect.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

class Registry {
 public:
  /// The shipped controllers and shapes, the defaults first (paper-pid, circle).
  static Registry builtin();

  /// Throws std::logic_error for an empty or duplicate name or a missing factory.
  void add(ControllerType type);
  void add(TrajectoryType type);
  /// Also for a name of a built-in part of a plant (robot, friction, disturbance, actuator,
  /// sensing, seed). The built-in registry has no module effect yet: the five built-in effects
  /// need integration of their own (docs/model.md §10).
  void add(PlantEffectType type);

  /// By name, or nullptr.
  std::shared_ptr<const ControllerType> findController(std::string_view name) const;
  /// By name; throws std::invalid_argument "FIELD: expected one of …, got 'NAME'".
  std::shared_ptr<const ControllerType> controller(std::string_view name, std::string_view field = "controller.name") const;
  /// By name; throws std::invalid_argument "FIELD: expected circle, infinity, line, waypoints, lap or recorded, got "NAME"".
  std::shared_ptr<const TrajectoryType> trajectory(std::string_view name, std::string_view field = "trajectory.type") const;

  const std::vector<std::shared_ptr<const ControllerType>>& controllers() const { return controllers_; }
  const std::vector<std::shared_ptr<const TrajectoryType>>& trajectories() const { return trajectories_; }
  /// By name, or nullptr.
  std::shared_ptr<const PlantEffectType> findPlantEffect(std::string_view name) const;
  const std::vector<std::shared_ptr<const PlantEffectType>>& plantEffects() const { return plant_effects_; }
  /// "paper-pid, velocity-pid, …": for help texts.
  std::string controllerNames(std::string_view separator = ", ") const;

 private:
  std::vector<std::shared_ptr<const ControllerType>> controllers_;
  std::vector<std::shared_ptr<const TrajectoryType>> trajectories_;
  std::vector<std::shared_ptr<const PlantEffectType>> plant_effects_;
};

/// The parts of a plant that are not modules, as the scenario file names them (beside them a
/// plant has its seed).
const std::vector<std::string>& builtinPlantParts();

/// The built-in registry, made once and never changed (safe to read from any thread).
const Registry& builtinRegistry();

/// A built-in controller by name with these parameters (throws naming "controller.name" or the
/// bad parameter): for tests, benchmarks and tools that need no scenario.
std::unique_ptr<Controller> makeController(std::string_view name, const Gains& gains, const RobotDynamics& model,
                                           const FractionalParams& fractional = {});

}  // namespace wmr
