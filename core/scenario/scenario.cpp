#include "scenario/scenario.hpp"

#include "common/demand.hpp"
#include "common/value_check.hpp"

namespace wmr {

PlantState InitialState::toPlantState() const {
  PlantState s;
  s << x_m, y_m, theta_rad, v_mps, omega_radps;
  return s;
}

void Scenario::validate() const {
  // The name becomes part of output file names: keep it to a portable set.
  const bool portable = !name.empty() && name.find_first_not_of(
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") == std::string::npos &&
      name[0] != '.';
  if (!portable) throwInvalid("name", "letters, digits, '.', '_' or '-' (not starting with '.')", "\"" + name + "\"");
  robot.validate();
  trajectory.validate();
  requireFinite("initial.x_m", initial.x_m);
  requireFinite("initial.y_m", initial.y_m);
  requireFinite("initial.theta_rad", initial.theta_rad);
  requireFinite("initial.v_mps", initial.v_mps);
  requireFinite("initial.omega_radps", initial.omega_radps);
  simulation.validate();
  gains.validate("controller.gains");
  fractional.validate("controller.fractional");
  WMR_DEMAND(controller != nullptr);
  (void)controller->make(params(), RobotDynamics(robot));  // the controller's own checks
  if (paper_mse) {
    requireNonNegative("paper_mse.x", paper_mse->x);
    requireNonNegative("paper_mse.y", paper_mse->y);
    requireNonNegative("paper_mse.theta", paper_mse->theta);
  }
  if (target_mse) {
    requirePositive("target_mse.x", target_mse->x);
    requirePositive("target_mse.y", target_mse->y);
    requirePositive("target_mse.theta", target_mse->theta);
  }
}

}  // namespace wmr
