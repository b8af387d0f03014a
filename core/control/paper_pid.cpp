#include "control/paper_pid.hpp"

namespace wmr {

ControlCommand PaperPid::compute(const ReferenceSample& ref, const PlantState& state,
                                 double sample_period_s, ControllerMemory& memory) const {
  ControlCommand cmd;
  cmd.law = law(ref, state);
  cmd.velocity = cmd.law.v_c;
  const Eigen::Vector2d u2 = pid(cmd.law.u1, sample_period_s, memory);  // eq. (36-37), ē = u1
  cmd.tau = torqueFor(state, u2);                                       // eq. (39)
  return cmd;
}

}  // namespace wmr
