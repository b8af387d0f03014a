#include "control/controller.hpp"

namespace wmr {

Controller::Controller(const Gains& gains, const RobotDynamics& model) : gains_(gains), model_(model) {
  gains_.validate();
}

ControlCommand Controller::compute(const ReferenceSample& ref, const PlantState& s, double sample_period_s,
                                   ControllerState& state) const {
  using namespace state_index;
  ControlCommand cmd;
  cmd.law = backstepping(gains_, ref, s[kX], s[kY], s[kTheta], s[kV], s[kOmega]);
  cmd.velocity = cmd.law.v_c;
  cmd.tau = torque(cmd.law, s, sample_period_s, state);
  return cmd;
}

WheelTorque Controller::torqueFor(const PlantState& s, const Eigen::Vector2d& u2) const {
  return model_.computedTorque(s.segment<2>(state_index::kV), u2);
}

Eigen::Vector2d Controller::pid(const Eigen::Vector2d& input, double sample_period_s, PidState& state) const {
  state.integral_before = state.integral;
  state.integral += sample_period_s * input;
  const Eigen::Vector2d derivative =
      state.has_previous ? Eigen::Vector2d((input - state.previous) / sample_period_s) : Eigen::Vector2d::Zero();
  state.previous = input;
  state.has_previous = true;
  return gains_.Kp * input + gains_.Ki * state.integral + gains_.Kd * derivative;
}

void Controller::onSaturated(ControllerState& state) const {
  if (auto* pid_state = dynamic_cast<PidState*>(&state)) pid_state->integral = pid_state->integral_before;
}

}  // namespace wmr
