#include "control/computed_torque.hpp"

#include "control/controller_type.hpp"

namespace wmr {

WheelTorque ComputedTorque::torque(const BacksteppingOutput& law, const PlantState& plant, double /*sample_period_s*/,
                                   ControllerState& /*state*/) const {
  return torqueFor(plant, law.u1);
}

ControllerType computedTorqueType() {
  return {"computed-torque", "backstepping with computed torque for u2 = u1, eq. (23) and (38); no PID",
          parameterMask({"k1", "k2", "k3", "k4"}), false,
          [](const ControllerParams& p, const RobotDynamics& model) {
            return std::make_unique<ComputedTorque>(p.gains, model);
          }};
}

}  // namespace wmr
