#include "control/controller.hpp"

#include "control/computed_torque.hpp"
#include "control/fopid.hpp"
#include "control/kinematic.hpp"
#include "control/paper_pid.hpp"
#include "control/velocity_pid.hpp"
#include "common/value_check.hpp"

namespace wmr {

Controller::Controller(const Gains& gains, const RobotDynamics& model) : gains_(gains), model_(model) {
  gains_.validate();
}

BacksteppingOutput Controller::law(const ReferenceSample& ref, const PlantState& s) const {
  using namespace state_index;
  return backstepping(gains_, ref, s[kX], s[kY], s[kTheta], s[kV], s[kOmega]);
}

WheelTorque Controller::torqueFor(const PlantState& s, const Eigen::Vector2d& u2) const {
  return model_.computedTorque(s.tail<2>(), u2);
}

Eigen::Vector2d Controller::pid(const Eigen::Vector2d& input, double sample_period_s,
                                ControllerMemory& memory) const {
  memory.integral += sample_period_s * input;
  const Eigen::Vector2d derivative =
      memory.has_previous ? Eigen::Vector2d((input - memory.previous) / sample_period_s)
                          : Eigen::Vector2d::Zero();
  memory.previous = input;
  memory.has_previous = true;
  return gains_.Kp * input + gains_.Ki * memory.integral + gains_.Kd * derivative;
}

std::unique_ptr<Controller> makeController(const std::string& name, const Gains& gains, const RobotDynamics& model,
                                           const FractionalParams& fractional) {
  if (name == "fopid") return std::make_unique<Fopid>(gains, model, fractional);
  if (name == "paper-pid") return std::make_unique<PaperPid>(gains, model);
  if (name == "velocity-pid") return std::make_unique<VelocityPid>(gains, model);
  if (name == "computed-torque") return std::make_unique<ComputedTorque>(gains, model);
  if (name == "kinematic") return std::make_unique<Kinematic>(gains, model);
  std::string expected = "one of";
  for (const auto n : kControllerNames) {
    expected += ' ';
    expected += n;
  }
  std::string got = "'";
  got += name;
  got += '\'';
  throwInvalid("controller.name", expected, got);
}

}  // namespace wmr
