#include "sim/simulator.hpp"

#include <cmath>

#include "common/vector_state.hpp"

namespace wmr {

Simulator::Simulator(const Trajectory& trajectory, const Controller& controller,
                     const SimulationSettings& settings)
    : trajectory_(trajectory), controller_(controller), settings_(settings) {
  settings_.validate();
}

RunSummary Simulator::run(const PlantState& initial, RunLog* log, std::stop_token stop) const {
  clearUpperVectorState();  // this thread may have inherited a creator's dirty vector state
  using namespace state_index;
  const std::size_t n = settings_.sampleCount();
  const double t0 = settings_.sample_period_s;
  const std::size_t substeps = settings_.substeps();
  const double h = t0 / static_cast<double>(substeps);
  const DivergenceLimits& limits = settings_.limits;
  const RobotDynamics& model = controller_.model();
  const bool velocity_actuated = controller_.actuation() == Actuation::Velocity;
  const double k2 = controller_.gains().k2;

  if (log != nullptr) {
    log->samples.clear();
    log->samples.reserve(n + 1);
  }
  RunSummary summary;
  MetricsAccumulator metrics(t0);
  const std::unique_ptr<ControllerState> memory = controller_.makeState();
  DormandPrince adaptive(settings_.tolerance, settings_.step_s);
  PlantState state = initial;
  WheelTorque tau = WheelTorque::Zero();

  const auto torque_rhs = [&](const PlantState& s) { return model.derivative(s, tau); };
  const auto kinematic_rhs = [](const PlantState& s) {
    PlantState d;
    d << s[kV] * std::cos(s[kTheta]), s[kV] * std::sin(s[kTheta]), s[kOmega], 0.0, 0.0;
    return d;
  };
  // Inside a hold the yaw coupling can grow ω by orders of magnitude (docs/model.md §8), so the
  // velocity limits are checked after every RK4 substep, not only at the samples: a run stops
  // before its numbers become meaningless. Returns the time the check failed, if it did.
  const auto out_of_bounds = [&](const PlantState& s) {
    return !s.allFinite() || std::abs(s[kV]) > limits.max_speed_mps ||
           std::abs(s[kOmega]) > limits.max_yaw_rate_radps;
  };
  const auto advance = [&](const auto& rhs, double t_start) -> std::optional<double> {
    if (settings_.integrator == Integrator::Rk45) {
      if (!adaptive.integrate(rhs, state, t0) || out_of_bounds(state)) return t_start + t0;
      return std::nullopt;
    }
    for (std::size_t j = 0; j < substeps; ++j) {
      state = rk4Step(rhs, state, h);
      summary.rhs_evaluations += 4;
      if (out_of_bounds(state)) return t_start + static_cast<double>(j + 1) * h;
    }
    return std::nullopt;
  };
  const auto diverge = [&](double t) {
    summary.status = RunStatus::Diverged;
    summary.diverged_at_s = t;
  };

  for (std::size_t k = 0; k <= n; ++k) {
    if ((k & 255u) == 255u && stop.stop_requested()) {
      summary.cancelled = true;
      break;
    }
    // t_k from k, not by accumulation, so that sample times carry no drift.
    const double t = static_cast<double>(k) * t0;
    const ReferenceSample ref = trajectory_.at(t);
    const ControlCommand cmd = controller_.compute(ref, state, t0, *memory);
    if (!cmd.tau.allFinite() || !cmd.velocity.allFinite()) {
      diverge(t);
      break;
    }

    Sample sample{t,
                  state[kX], state[kY], state[kTheta],
                  ref.x, ref.y, ref.theta,
                  cmd.law.error.e1, cmd.law.error.e2, cmd.law.error.e3,
                  state[kV], state[kOmega],
                  cmd.velocity[0], cmd.velocity[1],
                  cmd.tau[0], cmd.tau[1],
                  lyapunov(cmd.law.error, k2)};
    if (log != nullptr) log->samples.push_back(sample);
    metrics.add(sample);
    ++summary.samples;

    if (std::abs(ref.x - state[kX]) > limits.max_position_error_m ||
        std::abs(ref.y - state[kY]) > limits.max_position_error_m ||
        std::abs(state[kV]) > limits.max_speed_mps || std::abs(state[kOmega]) > limits.max_yaw_rate_radps) {
      diverge(t);
      break;
    }
    if (k == n) break;  // the last sample is scored, not integrated past

    std::optional<double> failed_at;
    if (velocity_actuated) {
      state[kV] = cmd.velocity[0];
      state[kOmega] = cmd.velocity[1];
      failed_at = advance(kinematic_rhs, t);
    } else {
      tau = cmd.tau;
      failed_at = advance(torque_rhs, t);
    }
    if (failed_at) {
      diverge(*failed_at);
      break;
    }
  }
  summary.rhs_evaluations += adaptive.evaluations();
  summary.metrics = metrics.result();
  return summary;
}

}  // namespace wmr
