#include "control/velocity_pid.hpp"

#include "control/controller_type.hpp"

namespace wmr {

WheelTorque VelocityPid::torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                                ControllerState& state) const {
  const Eigen::Vector2d e_c = law.v_c - plant.segment<2>(state_index::kV);
  const Eigen::Vector2d u2 = law.v_c_dot + pid(e_c, sample_period_s, stateAs<PidState>(state));
  return torqueFor(plant, u2);
}

ControllerType velocityPidType() {
  return {"velocity-pid", "backstepping, then a PID on the velocity error V_c − V with V̇_c fed forward (k4 unused)",
          parameterMask({"Kp", "Ki", "Kd", "k1", "k2", "k3"}), false,
          [](const ControllerParams& p, const RobotDynamics& model) { return std::make_unique<VelocityPid>(p.gains, model); }};
}

}  // namespace wmr
