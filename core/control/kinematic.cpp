#include "control/kinematic.hpp"

namespace wmr {

ControlCommand Kinematic::compute(const ReferenceSample& ref, const PlantState& state,
                                  double /*sample_period_s*/, ControllerMemory& /*memory*/) const {
  ControlCommand cmd;
  cmd.law = law(ref, state);
  cmd.velocity = cmd.law.v_c;
  return cmd;
}

}  // namespace wmr
