#pragma once
// Baseline: computed-torque backstepping, u2 = u1 of eq. (23), τ = B̄⁻¹(M̄ u1 + V̄ V).
// Uses k1 … k4; Kp, Ki, Kd are ignored.

#include "control/controller.hpp"
#include "control/controller_type.hpp"

namespace wmr {

class ComputedTorque final : public Controller {
 public:
  using Controller::Controller;
  std::string name() const override { return "computed-torque"; }

 protected:
  WheelTorque torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                     ControllerState& state) const override;
};

/// Its registry entry (registered in Registry::builtin()).
ControllerType computedTorqueType();

}  // namespace wmr
