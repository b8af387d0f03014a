#include "sim/simulator.hpp"

#include <algorithm>
#include <cmath>

#include "common/vector_state.hpp"
#include "sim/sensor.hpp"

namespace wmr {

namespace {
// Where the friction is stiff a substep is split into Strang pieces of at most 0.1 ms (docs/model.md
// §10): with 1 ms pieces the MSE of the six cases moves by up to 2e-6 against 0.01 ms ones, with
// 0.1 ms by 5e-7; such substeps are a few percent of a run.
constexpr double kStiffPiece_s = 1e-4;
}  // namespace

Simulator::Simulator(const Trajectory& trajectory, const Controller& controller,
                     const SimulationSettings& settings)
    : trajectory_(trajectory), controller_(controller), settings_(settings),
      owned_plant_(std::make_shared<const Plant>(controller.model().params())), plant_(owned_plant_.get()) {
  settings_.validate();
}

Simulator::Simulator(const Trajectory& trajectory, const Controller& controller, const SimulationSettings& settings,
                     const Plant& plant)
    : trajectory_(trajectory), controller_(controller), settings_(settings), plant_(&plant) {
  settings_.validate();
  plant.settings().validateFor(settings_.duration_s, settings_.sample_period_s);
}

namespace {

/// The plant's integration over one run (docs/model.md §7, §10): the state, the torque acting on
/// it, the integrators and the disturbance's edges. Each path of the integration is a named
/// function: the paper's plant, the kinematic (velocity-actuated) model, the plant with forces
/// (and its stiff friction pieces), over an interval cut at the disturbance's edges.
class PlantIntegration {
 public:
  PlantIntegration(const Plant& plant, const SimulationSettings& settings, bool velocity_actuated,
                   const PlantState& initial, RunSummary& summary)
      : state(initial), plant_(plant), settings_(settings), velocity_actuated_(velocity_actuated),
        friction_(plant.hasFriction()), substeps_(settings.substeps()), t0_(settings.sample_period_s),
        limits_(settings.limits), adaptive_(settings.tolerance, settings.step_s), edges_(plant.disturbanceEdges()),
        summary_(summary) {}

  /// Integrates [t_start, t_start + span), cut at the disturbance's steps inside it (integration
  /// edges: each piece's stages see the step on the piece's side, the piece's end stage included;
  /// at its end the step is the next piece's). Returns the time a check failed, if one did.
  std::optional<double> integrate(double t_start, double span) {
    double a = t_start;
    const double b = t_start + span;
    // An edge within rounding of an end is at that end: the piece's side alone decides it.
    const auto near = [](double x, double y) { return std::abs(x - y) <= 1e-12 * (1.0 + std::abs(y)); };
    if (!velocity_actuated_)
      for (const double e : edges_) {
        if (e <= a || e >= b || near(e, a) || near(e, b)) continue;
        piece_side_ = 0.5 * (a + e);
        if (const std::optional<double> failed = integratePiece(a, e - a)) return failed;
        a = e;
      }
    piece_side_ = 0.5 * (a + b);
    return integratePiece(a, a == t_start ? span : b - a);
  }
  std::size_t adaptiveEvaluations() const { return adaptive_.evaluations(); }

  PlantState state;
  WheelTorque tau = WheelTorque::Zero();  ///< the torque acting on the plant now

 private:
  std::optional<double> integratePiece(double t_start, double span) {
    // The paper's plant gets a right-hand side of its own: through Plant::derivative's branch the
    // returned state is copied through memory, which stalls (measured: 0.86 ms against 0.43 ms).
    if (velocity_actuated_) return advance(kinematicRhs, t_start, span);
    if (plant_.hasForces()) return advanceForced(t_start, span);
    const RobotDynamics& dynamics = plant_.dynamics();
    return advance([&](double, const PlantState& s) { return dynamics.derivative(s, tau); }, t_start, span);
  }

  static PlantState kinematicRhs(double, const PlantState& s) {
    using namespace state_index;
    PlantState d;
    d << s[kV] * std::cos(s[kTheta]), s[kV] * std::sin(s[kTheta]), s[kOmega], 0.0, 0.0, s[kV];
    return d;
  }
  /// With friction or disturbance (docs/model.md §10); `piece_side_` is a time inside the piece.
  PlantState forcedRhs(double t, const PlantState& s) const { return plant_.forcedDerivative(t, piece_side_, s, tau, true); }
  PlantState smoothRhs(double t, const PlantState& s) const { return plant_.forcedDerivative(t, piece_side_, s, tau, false); }

  /// Inside a hold the yaw coupling can grow ω by orders of magnitude (docs/model.md §8), so the
  /// velocity limits are checked after every RK4 substep, not only at the samples: a run stops
  /// before its numbers become meaningless.
  bool outOfBounds(const PlantState& s) const {
    using namespace state_index;
    return !s.allFinite() || std::abs(s[kV]) > limits_.max_speed_mps || std::abs(s[kOmega]) > limits_.max_yaw_rate_radps;
  }
  /// A whole period takes the settings' n substeps, a part of one (the two sides of a delay) the
  /// fewest of at most step_s.
  std::size_t stepsFor(double span) const {
    return span == t0_ ? substeps_ : static_cast<std::size_t>(std::max(1.0, std::ceil(span / settings_.step_s - 1e-9)));
  }

  /// RK4 (or RK45) of a right-hand side over [t_start, t_start + span).
  template <typename Rhs>
  std::optional<double> advance(const Rhs& rhs, double t_start, double span) {
    if (span <= 0.0) return std::nullopt;
    if (settings_.integrator == Integrator::Rk45) {
      if (!adaptive_.integrateAt(rhs, state, t_start, span) || outOfBounds(state)) return t_start + span;
      return std::nullopt;
    }
    const std::size_t steps = stepsFor(span);
    const double h = span / static_cast<double>(steps);
    for (std::size_t j = 0; j < steps; ++j) {
      state = rk4StepAt(rhs, t_start + static_cast<double>(j) * h, state, h);
      summary_.rhs_evaluations += 4;
      if (outOfBounds(state)) return t_start + static_cast<double>(j + 1) * h;
    }
    return std::nullopt;
  }

  /// Near zero wheel speed the smoothed Coulomb friction is stiff (docs/model.md §10): such a
  /// substep is cut into pieces of at most kStiffPiece_s; a piece still stiff on its own is split
  /// (Strang): half the rest by RK4, the friction by backward Euler, the other half by RK4.
  void stiffSubstep(double t, double h) {
    const auto forced = [this](double tt, const PlantState& s) { return forcedRhs(tt, s); };
    const auto smooth = [this](double tt, const PlantState& s) { return smoothRhs(tt, s); };
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(h / kStiffPiece_s - 1e-9)));
    const double piece = h / static_cast<double>(pieces);
    for (std::size_t p = 0; p < pieces; ++p) {
      const double tp = t + static_cast<double>(p) * piece;
      const PlantState rate = forced(tp, state);
      if (!plant_.frictionStiff(state, rate, piece)) {
        state = rk4StepFrom(forced, tp, state, rate, piece);
        summary_.rhs_evaluations += 4;
      } else {
        state = rk4StepAt(smooth, tp, state, 0.5 * piece);
        plant_.frictionImplicitStep(state, piece);
        state = rk4StepAt(smooth, tp + 0.5 * piece, state, 0.5 * piece);
        summary_.rhs_evaluations += 9;
      }
    }
  }

  /// Whether two pieces' sides see the same steps (no edge between them).
  bool sameSide(double a, double b) const {
    for (const double e : edges_)
      if ((a >= e) != (b >= e)) return false;
    return true;
  }

  /// RK4 on the plant with forces. The disturbance depends on time only, so it is taken once per
  /// stage time, t, t + h/2 and t + h (the next substep's t), not once per stage. Flattened, so
  /// that its RK4 stages are inlined as they were when this was a lambda inside Simulator::run
  /// (without it the forced plants ran 10-20 % slower, BM_PlantEffectsCircleOne); the state and
  /// the torque are locals for the same reason.
  std::optional<double> advanceForced(double t_start, double span) {
    if (span <= 0.0) return std::nullopt;
    if (settings_.integrator == Integrator::Rk45)
      return advance([this](double t, const PlantState& s) { return forcedRhs(t, s); }, t_start, span);
    // Without module effects the loop is the one it was before them, to the instruction (with a
    // run-time test in every stage the disturbed plant ran 10 % slower, BM_PlantEffectsCircleOne).
    return plant_.hasModules() ? advanceForcedRk4<true>(t_start, span) : advanceForcedRk4<false>(t_start, span);
  }

  template <bool kModules>
  [[gnu::flatten]] std::optional<double> advanceForcedRk4(double t_start, double span) {
    const Plant& plant = plant_;
    const WheelTorque torque = tau;
    const double side = piece_side_;
    const bool friction = friction_;
    const std::size_t steps = stepsFor(span);
    const double h = span / static_cast<double>(steps);
    // A module effect's term is added to the torque and the disturbance's accelerations at the
    // stage's time (one return path either way: the state is built in place).
    const auto f = [&](double stage, const PlantState& y, const Eigen::Vector2d& d) {
      if constexpr (kModules) {
        WheelTorque total = torque;
        Eigen::Vector2d accel = d;
        plant.addModules(stage, y, total, accel);
        return plant.forcedDerivative(y, total, true, accel[0], accel[1]);
      } else {
        (void)stage;
        return plant.forcedDerivative(y, torque, true, d[0], d[1]);
      }
    };
    // A segment starting where the last one ended (the two sides of a delay, the next sample)
    // reuses its end value: the two times differ by rounding at most.
    Eigen::Vector2d d0 = std::abs(t_start - last_end_t_) <= 1e-12 * (1.0 + t_start) && sameSide(last_end_side_, side)
                             ? last_end_accel_
                             : plant.disturbanceAcceleration(t_start, side);
    PlantState y = state;
    std::size_t evaluations = 0;
    std::optional<double> failed;
    for (std::size_t j = 0; j < steps; ++j) {
      const double t = t_start + static_cast<double>(j) * h, t_end = t_start + static_cast<double>(j + 1) * h;
      const Eigen::Vector2d d1 = plant.disturbanceAcceleration(t_end, side);
      const PlantState k1 = f(t, y, d0);
      if (friction && plant.frictionStiff(y, k1, h)) {
        state = y;
        stiffSubstep(t, h);
        y = state;
        evaluations += 1;
      } else {
        // RK4's later stages are at t + h/2 (twice) and t + h: each takes its disturbance here.
        const Eigen::Vector2d dh = plant.disturbanceAcceleration(t + 0.5 * h, side);
        const auto at = [&](double stage) -> const Eigen::Vector2d& { return stage == t + h ? d1 : dh; };
        if (friction && plant.slipping(y, k1, h)) {
          // The usual case: the Coulomb part is constant over the substep (the same numbers as
          // tanh's ±1 gives, up to the order of the additions).
          const WheelTorque net = plant.lessCoulomb(y, torque);
          y = rk4StepFrom([&](double stage, const PlantState& x) {
            const Eigen::Vector2d& d = at(stage);
            if constexpr (kModules) {
              WheelTorque total = net;
              Eigen::Vector2d accel = d;
              plant.addModules(stage, x, total, accel);
              return plant.slippingDerivative(x, total, accel[0], accel[1]);
            } else {
              return plant.slippingDerivative(x, net, d[0], d[1]);
            }
          }, t, y, k1, h);
        } else {
          y = rk4StepFrom([&](double stage, const PlantState& x) { return f(stage, x, at(stage)); }, t, y, k1, h);
        }
        evaluations += 4;
      }
      d0 = d1;
      if (outOfBounds(y)) {
        failed = t_end;
        break;
      }
    }
    state = y;
    summary_.rhs_evaluations += evaluations;
    if (failed) return failed;
    last_end_t_ = t_start + static_cast<double>(steps) * h;
    last_end_side_ = side;
    last_end_accel_ = d0;
    return std::nullopt;
  }

  const Plant& plant_;
  const SimulationSettings& settings_;
  const bool velocity_actuated_, friction_;
  const std::size_t substeps_;
  const double t0_;
  const DivergenceLimits& limits_;
  DormandPrince adaptive_;
  const std::vector<double> edges_;  ///< the disturbance's steps (Plant::disturbanceEdges)
  double piece_side_ = 0.0;
  double last_end_t_ = std::nan(""), last_end_side_ = std::nan("");
  Eigen::Vector2d last_end_accel_ = Eigen::Vector2d::Zero();
  RunSummary& summary_;
};

}  // namespace

RunSummary Simulator::run(const PlantState& initial, RunLog* log, std::stop_token stop,
                          std::atomic<std::size_t>* samples_done) const {
  clearUpperVectorState();  // this thread may have inherited a creator's dirty vector state
  using namespace state_index;
  const std::size_t n = settings_.sampleCount();
  const double t0 = settings_.sample_period_s;
  const DivergenceLimits& limits = settings_.limits;
  const Plant& plant = *plant_;
  const bool velocity_actuated = controller_.actuation() == Actuation::Velocity;
  const double k2 = controller_.gains().k2;
  const std::optional<SensingParams>& sensing = plant.settings().sensing;
  // docs/model.md §10: τ_k acts from t_k + delay; before that the previous command still does.
  const double delay = sensing ? sensing->delay_s : 0.0;
  Sensor sensor(sensing ? &*sensing : nullptr, plant.settings().seed, controller_.model().params(),
                plant.dynamics().params(), initial, t0);
  const bool friction = plant.hasFriction();

  if (log != nullptr) {
    log->samples.clear();
    log->samples.reserve(n + 1);
  }
  RunSummary summary;
  MetricsAccumulator metrics(t0);
  const std::unique_ptr<ControllerState> memory = controller_.makeState();
  PlantIntegration plant_run(plant, settings_, velocity_actuated, initial, summary);
  PlantState& state = plant_run.state;
  WheelTorque& tau = plant_run.tau;
  const auto integrate = [&](double t_start, double span) { return plant_run.integrate(t_start, span); };
  const auto diverge = [&](double t) {
    summary.status = RunStatus::Diverged;
    summary.diverged_at_s = t;
  };

  // A sample on a plant with friction can cost a hundred times more (its stiff pieces): the stop
  // request is looked at every 16 samples there, every 256 elsewhere.
  const std::size_t stop_mask = friction ? 15u : 255u;
  for (std::size_t k = 0; k <= n; ++k) {
    if ((k & stop_mask) == stop_mask) {
      if (samples_done) samples_done->store(k, std::memory_order_relaxed);
      if (stop.stop_requested()) {
        summary.cancelled = true;
        break;
      }
    }
    // t_k from k, not by accumulation, so that sample times carry no drift.
    const double t = static_cast<double>(k) * t0;
    const ReferenceSample ref = trajectory_.at(t);
    const PlantState measured = sensor.measure(k, state);
    const ControlCommand cmd = controller_.compute(ref, measured, t0, *memory);
    if (!cmd.tau.allFinite() || !cmd.velocity.allFinite()) {
      diverge(t);
      break;
    }
    // The scores are the true state's, whatever the controller read.
    const TrackingError error =
        sensor.active() ? trackingError(ref, state[kX], state[kY], state[kTheta]) : cmd.law.error;

    Sample sample{t,
                  state[kX], state[kY], state[kTheta],
                  ref.x, ref.y, ref.theta,
                  error.e1, error.e2, error.e3,
                  state[kV], state[kOmega],
                  cmd.velocity[0], cmd.velocity[1],
                  cmd.tau[0], cmd.tau[1],
                  sensor.active() ? lyapunov(error, k2) : lyapunov(error, k2, cmd.law.cos_e3),
                  measured[kX], measured[kY], measured[kTheta],
                  measured[kV], measured[kOmega],
                  cmd.tau[0], cmd.tau[1]};
    const bool out = std::abs(ref.x - state[kX]) > limits.max_position_error_m ||
                     std::abs(ref.y - state[kY]) > limits.max_position_error_m ||
                     std::abs(state[kV]) > limits.max_speed_mps || std::abs(state[kOmega]) > limits.max_yaw_rate_radps;

    std::optional<double> failed_at;
    WheelTorque applied = cmd.tau;
    if (!velocity_actuated) {
      // Until t_k + delay the previous torque acts; the drive then clamps τ_k at the wheel speeds
      // of that instant (docs/model.md §10).
      const PlantState at_sample = state;
      if (!out && k < n && delay > 0.0) failed_at = integrate(t, delay);
      bool clamped = false;
      applied = plant.saturate(cmd.tau, failed_at ? at_sample : state, clamped);
      if (clamped) {
        ++summary.saturated_samples;
        controller_.onSaturated(*memory);  // anti-windup
      }
      sample.tau_r = applied[0];
      sample.tau_l = applied[1];
    } else if (!out && k < n && delay > 0.0) {
      failed_at = integrate(t, delay);  // the robot keeps its velocities until V_c is set
    }
    if (log != nullptr) log->samples.push_back(sample);
    metrics.add(sample);
    ++summary.samples;

    if (out) {
      diverge(t);
      break;
    }
    if (failed_at) {
      diverge(*failed_at);
      break;
    }
    if (k == n) break;  // the last sample is scored, not integrated past

    if (velocity_actuated) {
      state[kV] = cmd.velocity[0];
      state[kOmega] = cmd.velocity[1];
    } else {
      tau = applied;
    }
    failed_at = integrate(t + delay, t0 - delay);
    if (failed_at) {
      diverge(*failed_at);
      break;
    }
  }
  summary.rhs_evaluations += plant_run.adaptiveEvaluations();
  summary.metrics = metrics.result();
  return summary;
}

}  // namespace wmr
