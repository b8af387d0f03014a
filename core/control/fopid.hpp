#pragma once
// The fractional-order PID of the paper's comparison (its ref. [27], Table 3; docs/model.md §6) in the
// place of the paper's PID: with ē = u1 of eq. (23),
//   u2 = Kp ē + Ki D^(−λ) ē + Kd D^(μ) ē,   τ = B̄⁻¹(M̄ u2 + V̄ V),
// discretised by Grünwald-Letnikov with a finite memory (control/fractional.hpp). As for the PID,
// the derivative term is zero at the first sample. With λ = μ = 1 and a memory covering the run
// it is the paper's PID (to rounding: the sums run in another order).

#include "control/controller.hpp"
#include "control/fractional.hpp"
#include "control/controller_type.hpp"

namespace wmr {

/// The last `memory` inputs ē, a ring buffer, and how many were seen.
struct FopidState final : ControllerState {
  std::vector<Eigen::Vector2d> history;
  std::size_t samples = 0;
};

class Fopid final : public Controller {
 public:
  Fopid(const Gains& gains, const RobotDynamics& model, const FractionalParams& fractional);
  std::string name() const override { return "fopid"; }
  std::unique_ptr<ControllerState> makeState() const override;
  const FractionalParams& fractional() const { return fractional_; }

 protected:
  WheelTorque torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                     ControllerState& state) const override;

 private:
  FractionalParams fractional_;
  std::vector<double> integral_weights_;    // order −λ
  std::vector<double> derivative_weights_;  // order μ
};

/// Its registry entry (registered in Registry::builtin()).
ControllerType fopidType();

}  // namespace wmr
