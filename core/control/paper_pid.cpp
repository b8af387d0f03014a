#include "control/paper_pid.hpp"

#include "control/controller_type.hpp"

namespace wmr {

WheelTorque PaperPid::torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                             ControllerState& state) const {
  const Eigen::Vector2d u2 = pid(law.u1, sample_period_s, stateAs<PidState>(state));  // eq. (35-36), ē = u1
  return torqueFor(plant, u2);                                                             // eq. (39)
}

ControllerType paperPidType() {
  return {"paper-pid", "the paper's: backstepping, then a PID on ē = u1 and computed torque, eq. (35-39)",
          parameterMask({"Kp", "Ki", "Kd", "k1", "k2", "k3", "k4"}), false,
          [](const ControllerParams& p, const RobotDynamics& model) { return std::make_unique<PaperPid>(p.gains, model); }};
}

}  // namespace wmr
