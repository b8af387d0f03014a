#pragma once
// Baseline: kinematic control only. The robot's body velocity is set to V_c of eq. (22) at each
// sample and held (perfect velocity tracking, no dynamics); uses k1, k2, k3. No torques exist
// in this idealisation, so τ is recorded as 0.

#include "control/controller.hpp"
#include "control/controller_type.hpp"

namespace wmr {

class Kinematic final : public Controller {
 public:
  using Controller::Controller;
  std::string name() const override { return "kinematic"; }
  Actuation actuation() const override { return Actuation::Velocity; }

 protected:
  WheelTorque torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                     ControllerState& state) const override;
};

/// Its registry entry (registered in Registry::builtin()).
ControllerType kinematicType();

}  // namespace wmr
