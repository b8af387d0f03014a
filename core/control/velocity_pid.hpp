#pragma once
// Velocity-loop structure (docs/model.md §4, a setting): PID on the velocity error e_c = V_c − V
// with V̇_c as feed-forward,  u2 = V̇_c + Kp e_c + Ki ∫e_c dt + Kd ė_c,  τ = B̄⁻¹(M̄ u2 + V̄ V).
// k4 is not used: Kp takes its place.

#include "control/controller.hpp"
#include "control/controller_type.hpp"

namespace wmr {

class VelocityPid final : public Controller {
 public:
  using Controller::Controller;
  std::string name() const override { return "velocity-pid"; }

 protected:
  WheelTorque torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                     ControllerState& state) const override;
};

/// Its registry entry (registered in Registry::builtin()).
ControllerType velocityPidType();

}  // namespace wmr
