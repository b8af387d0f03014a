#include "scenario/scenario.hpp"

#include "control/controller.hpp"
#include "common/value_check.hpp"

namespace wmr {

std::string trajectoryType(const TrajectorySpec& spec) {
  struct Namer {
    std::string operator()(const CircleParams&) const { return "circle"; }
    std::string operator()(const LemniscateParams&) const { return "infinity"; }
    std::string operator()(const LineParams&) const { return "line"; }
  };
  return std::visit(Namer{}, spec);
}

std::unique_ptr<Trajectory> makeTrajectory(const TrajectorySpec& spec) {
  struct Maker {
    std::unique_ptr<Trajectory> operator()(const CircleParams& p) const { return std::make_unique<Circle>(p); }
    std::unique_ptr<Trajectory> operator()(const LemniscateParams& p) const {
      return std::make_unique<Lemniscate>(p);
    }
    std::unique_ptr<Trajectory> operator()(const LineParams& p) const { return std::make_unique<Line>(p); }
  };
  return std::visit(Maker{}, spec);
}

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
  std::visit([](const auto& p) { p.validate(); }, trajectory);
  requireFinite("initial.x_m", initial.x_m);
  requireFinite("initial.y_m", initial.y_m);
  requireFinite("initial.theta_rad", initial.theta_rad);
  requireFinite("initial.v_mps", initial.v_mps);
  requireFinite("initial.omega_radps", initial.omega_radps);
  simulation.validate();
  gains.validate("controller.gains");
  fractional.validate("controller.fractional");
  (void)makeController(controller, gains, RobotDynamics(robot), fractional);  // checks the name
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
