#include "control/fopid.hpp"

#include "common/demand.hpp"
#include "control/controller_type.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

Fopid::Fopid(const Gains& gains, const RobotDynamics& model, const FractionalParams& fractional)
    : Controller(gains, model), fractional_(fractional) {
  fractional_.validate();
  integral_weights_ = grunwaldLetnikovWeights(-fractional_.lambda, fractional_.memory);
  derivative_weights_ = grunwaldLetnikovWeights(fractional_.mu, fractional_.memory);
}

std::unique_ptr<ControllerState> Fopid::makeState() const {
  auto state = std::make_unique<FopidState>();
  state->history.assign(fractional_.memory, Eigen::Vector2d::Zero());  // the one allocation of a run's memory
  return state;
}

WheelTorque Fopid::torque(const BacksteppingOutput& law, const PlantState& plant, double sample_period_s,
                          ControllerState& base_state) const {
  auto& memory = stateAs<FopidState>(base_state);
  const std::size_t m = fractional_.memory;
  WMR_DEMAND(memory.history.size() == m);
  const Eigen::Vector2d e = law.u1;  // ē = u1, eq. (36)
  const std::size_t k = memory.samples;
  memory.history[k % m] = e;
  memory.samples = k + 1;

  // Σ_j w_j ē_(k−j) over the memory, newest first: O(m) per sample, weights precomputed.
  const std::size_t terms = std::min(k + 1, m);
  Eigen::Vector2d integral = Eigen::Vector2d::Zero(), derivative = Eigen::Vector2d::Zero();
  for (std::size_t j = 0; j < terms; ++j) {
    const Eigen::Vector2d& past = memory.history[(k - j) % m];
    integral += integral_weights_[j] * past;
    derivative += derivative_weights_[j] * past;
  }
  integral *= std::pow(sample_period_s, fractional_.lambda);
  derivative *= k == 0 ? 0.0 : std::pow(sample_period_s, -fractional_.mu);  // D_0 = 0, as for the PID

  const Gains& g = gains();
  const Eigen::Vector2d u2 = g.Kp * e + g.Ki * integral + g.Kd * derivative;
  return torqueFor(plant, u2);
}

ControllerType fopidType() {
  return {"fopid", "the paper's comparison: a fractional-order PID (Grünwald-Letnikov) in the place of its PID",
          parameterMask({"Kp", "Ki", "Kd", "k1", "k2", "k3", "k4", "lambda", "mu"}), true,
          [](const ControllerParams& p, const RobotDynamics& model) {
            return std::make_unique<Fopid>(p.gains, model, p.fractional);
          }};
}

}  // namespace wmr
