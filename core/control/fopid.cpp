#include "control/fopid.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

Fopid::Fopid(const Gains& gains, const RobotDynamics& model, const FractionalParams& fractional)
    : Controller(gains, model), fractional_(fractional) {
  fractional_.validate();
  integral_weights_ = grunwaldLetnikovWeights(-fractional_.lambda, fractional_.memory);
  derivative_weights_ = grunwaldLetnikovWeights(fractional_.mu, fractional_.memory);
}

ControlCommand Fopid::compute(const ReferenceSample& ref, const PlantState& state, double sample_period_s,
                              ControllerMemory& memory) const {
  ControlCommand cmd;
  cmd.law = law(ref, state);
  cmd.velocity = cmd.law.v_c;
  const std::size_t m = fractional_.memory;
  if (memory.history.size() != m) {  // first sample of a run: the one allocation of its memory
    memory.history.assign(m, Eigen::Vector2d::Zero());
    memory.samples = 0;
  }
  const Eigen::Vector2d e = cmd.law.u1;  // ē = u1, eq. (36)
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
  cmd.tau = torqueFor(state, u2);
  return cmd;
}

}  // namespace wmr
