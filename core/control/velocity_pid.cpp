#include "control/velocity_pid.hpp"

namespace wmr {

ControlCommand VelocityPid::compute(const ReferenceSample& ref, const PlantState& state,
                                    double sample_period_s, ControllerMemory& memory) const {
  ControlCommand cmd;
  cmd.law = law(ref, state);
  cmd.velocity = cmd.law.v_c;
  const Eigen::Vector2d e_c = cmd.law.v_c - state.tail<2>();
  const Eigen::Vector2d u2 = cmd.law.v_c_dot + pid(e_c, sample_period_s, memory);
  cmd.tau = torqueFor(state, u2);
  return cmd;
}

}  // namespace wmr
