#include "control/computed_torque.hpp"

namespace wmr {

ControlCommand ComputedTorque::compute(const ReferenceSample& ref, const PlantState& state,
                                       double /*sample_period_s*/, ControllerMemory& /*memory*/) const {
  ControlCommand cmd;
  cmd.law = law(ref, state);
  cmd.velocity = cmd.law.v_c;
  cmd.tau = torqueFor(state, cmd.law.u1);
  return cmd;
}

}  // namespace wmr
