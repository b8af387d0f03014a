#include "control/kinematic.hpp"

#include "control/controller_type.hpp"

namespace wmr {

WheelTorque Kinematic::torque(const BacksteppingOutput& /*law*/, const PlantState& /*plant*/,
                              double /*sample_period_s*/, ControllerState& /*state*/) const {
  return WheelTorque::Zero();
}

ControllerType kinematicType() {
  return {"kinematic", "the kinematic law alone: the robot's velocity is set to V_c of eq. (22), no dynamics",
          parameterMask({"k1", "k2", "k3"}), false,
          [](const ControllerParams& p, const RobotDynamics& model) { return std::make_unique<Kinematic>(p.gains, model); }};
}

}  // namespace wmr
