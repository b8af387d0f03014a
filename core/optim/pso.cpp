#include "optim/pso.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "common/demand.hpp"
#include "common/value_check.hpp"
#include "optim/parallel_for.hpp"

namespace wmr {

std::string presetName(PsoPreset preset) {
  for (const PsoPresetEntry& e : kPsoPresets)
    if (e.preset == preset) return std::string(e.name);
  WMR_DEMAND(false);
  return {};
}

PsoPreset parsePreset(const std::string& name, const std::string& field) {
  std::vector<std::string> names;
  for (const PsoPresetEntry& e : kPsoPresets) {
    if (e.name == name) return e.preset;
    names.emplace_back(e.name);
  }
  throwInvalid(field, alternatives(names), "'" + name + "'");
}

PsoOptions PsoOptions::preset(PsoPreset preset) {
  PsoOptions o;  // the paper's: w = 1, c1 = c2 = 1 (section 4)
  if (preset == PsoPreset::Constriction) {
    // Clerc & Kennedy (2002): χ = 0.7298 with c1 = c2 = 2.05.
    o.constriction = 0.7298;
    o.c1 = o.c2 = 2.05;
  } else if (preset == PsoPreset::LinearInertia) {
    // Shi & Eberhart (1998): w from 0.9 down to 0.4, c1 = c2 = 2.
    o.inertia = 0.9;
    o.inertia_end = 0.4;
    o.c1 = o.c2 = 2.0;
  }
  return o;
}

void PsoOptions::validate(const Bounds& bounds) const {
  if (particles < 1) throwInvalid("pso.particles", "at least 1", std::to_string(particles));
  if (iterations < 1) throwInvalid("pso.iterations", "at least 1", std::to_string(iterations));
  requireNonNegative("pso.c1", c1);
  requireNonNegative("pso.c2", c2);
  requireNonNegative("pso.inertia", inertia);
  requireNonNegative("pso.inertia_end", inertia_end);
  requirePositive("pso.constriction", constriction);
  requireNonNegative("pso.velocity_clamp", velocity_clamp);
  requireNonNegative("pso.stall_tolerance", stall_tolerance);
  if (topology == Topology::Ring && ring_neighbours < 1)
    throwInvalid("pso.ring_neighbours", "at least 1", std::to_string(ring_neighbours));
  validateBoxAndPoints(bounds, initial_points, "pso");
}

Pso::Pso(PsoOptions options) : options_(std::move(options)) {}

OptimiserResult Pso::run(const Problem& problem, std::uint64_t seed, const IterationObserver& observer,
                         std::stop_token stop) const {
  const PsoOptions& options = options_;
  const Bounds bounds = problemBounds(problem, "pso");
  const std::size_t dim = problem.dimension();
  options.validate(bounds);

  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const std::size_t n = options.particles;
  const double infeasible = problem.infeasibleFrom();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  Point range(dim), v_max(dim);
  for (std::size_t d = 0; d < dim; ++d) {
    range[d] = bounds.upper[d] - bounds.lower[d];
    v_max[d] = options.velocity_clamp > 0 ? options.velocity_clamp * range[d] : std::numeric_limits<double>::infinity();
  }

  // Initial swarm: the given points (clamped into the box), then uniform random ones.
  std::vector<Point> x = initialPopulation(bounds, n, options.initial_points, rng);
  std::vector<Point> v(n, Point(dim, 0.0));

  BatchEvaluator evaluate(problem, resolveThreadCount(options.threads), stop);
  OptimiserResult result;
  std::vector<double> f;
  std::vector<Point> p_best = x;
  std::vector<double> p_fit(n, std::numeric_limits<double>::infinity());
  std::size_t g_index = 0;
  double last_best = std::numeric_limits<double>::infinity();
  std::size_t stalled_for = 0;

  for (std::size_t it = 1; it <= options.iterations; ++it) {
    if (it > 1) {
      // Linear inertia schedule over the update iterations 2 … iterations.
      const double span = options.iterations > 2 ? static_cast<double>(options.iterations - 2) : 1.0;
      const double progress = static_cast<double>(it - 2) / span;
      const double w = options.inertia + (options.inertia_end - options.inertia) * progress;
      for (std::size_t i = 0; i < n; ++i) {
        // Neighbourhood best: the swarm's (gbest) or the best of the ring around i (lbest).
        std::size_t guide = g_index;
        if (options.topology == Topology::Ring) {
          guide = i;
          const std::size_t k = std::min(options.ring_neighbours, (n - 1) / 2);
          for (std::size_t off = 1; off <= k; ++off) {
            for (const std::size_t j : {(i + off) % n, (i + n - off) % n})
              if (p_fit[j] < p_fit[guide]) guide = j;
          }
        }
        for (std::size_t d = 0; d < dim; ++d) {
          const double r1 = unit(rng), r2 = unit(rng);
          double vel = options.constriction * (w * v[i][d] + options.c1 * r1 * (p_best[i][d] - x[i][d]) +
                                               options.c2 * r2 * (p_best[guide][d] - x[i][d]));  // eq. (40)
          vel = std::clamp(vel, -v_max[d], v_max[d]);
          double pos = x[i][d] + vel;  // eq. (41)
          if (pos < bounds.lower[d] || pos > bounds.upper[d]) {
            if (options.boundary == BoundaryRule::Clamp) {
              pos = std::clamp(pos, bounds.lower[d], bounds.upper[d]);
              vel = 0.0;
            } else {  // reflect off the wall and reverse that velocity component
              pos = pos < bounds.lower[d] ? 2 * bounds.lower[d] - pos : 2 * bounds.upper[d] - pos;
              pos = std::clamp(pos, bounds.lower[d], bounds.upper[d]);
              vel = -vel;
            }
          }
          v[i][d] = vel;
          x[i][d] = pos;
        }
      }
    }

    if (!evaluate(x, f)) {
      result.status = OptimiserStatus::Cancelled;
      break;
    }
    result.evaluations += n;
    for (std::size_t i = 0; i < n; ++i) {
      if (f[i] < p_fit[i]) {
        p_fit[i] = f[i];
        p_best[i] = x[i];
      }
      if (p_fit[i] < p_fit[g_index]) g_index = i;
    }

    OptimiserIteration rec = makeIteration(it, x, f, p_best[g_index], p_fit[g_index], bounds, infeasible);
    rec.personal_best = p_best;
    rec.personal_best_fitness = p_fit;
    rec.evaluations = result.evaluations;
    rec.elapsed_s = elapsed();
    result.history.push_back(std::move(rec));
    if (observer) observer(result.history.back());

    const double best = p_fit[g_index];
    if (options.stall_iterations > 0) {
      const bool improved = std::isinf(last_best) ? std::isfinite(best)
                                                  : last_best - best > options.stall_tolerance * std::abs(last_best);
      stalled_for = improved ? 0 : stalled_for + 1;
      last_best = improved ? best : last_best;
      if (stalled_for >= options.stall_iterations) {
        result.status = OptimiserStatus::Stalled;
        break;
      }
    }
    if (stop.stop_requested() && it < options.iterations) {
      result.status = OptimiserStatus::Cancelled;
      break;
    }
  }

  result.best = p_best[g_index];
  result.best_fitness = p_fit[g_index];
  result.evaluations = evaluate.evaluated();  // an iteration a stop cut short included
  result.failed_evaluations = evaluate.failed();
  result.failure_log = evaluate.takeLog();
  result.elapsed_s = elapsed();
  return result;
}

}  // namespace wmr
