#pragma once
// The paper's controller (section 3, eq. 35-39): the PID's input is ē = u1 of eq. (23),
//   u2 = Kp ē + Ki ∫ē dt + Kd dē/dt   (the same three gains on both channels),
//   τ  = B̄⁻¹ (M̄ u2 + V̄ V)                                                 eq. (38-39).
// With Kp = 1, Ki = Kd = 0 it is exactly the computed-torque backstepping controller.

#include "control/controller.hpp"
#include "control/controller_type.hpp"

namespace wmr {

class PaperPid final : public Controller {
 public:
  using Controller::Controller;
  std::string name() const override { return "paper-pid"; }

 protected:
  WheelTorque torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                     ControllerState& state) const override;
};

/// Its registry entry (registered in Registry::builtin()).
ControllerType paperPidType();

}  // namespace wmr
