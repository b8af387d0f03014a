#pragma once
// Particle Swarm Optimisation, the paper's section 4, eq. (40-41), per particle i and dimension d:
//   v ← χ (w v + c1 r1 (p_best − x) + c2 r2 (g_best − x)),   x ← x + v
// with r1, r2 ~ U[0, 1] drawn afresh for every particle and dimension. The paper's preset is
// χ = 1, w = 1, c1 = c2 = 1, 50 particles, 50 iterations. MODEL.md §5 Choice: a velocity clamp
// (default 20 % of each range), box bounds and a boundary rule (clamp and zero that velocity).
//
// Deterministic: every random number comes from one generator seeded by `seed`, drawn on the
// calling thread in a fixed order (initial positions particle by particle, then per iteration r1,
// r2 per particle and dimension). Fitness evaluations of one iteration run in parallel and land
// in their particle's slot, so the result is bit-identical for any thread count.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "optim/problem.hpp"

namespace wmr {

enum class PsoPreset { Paper, Constriction, LinearInertia };
std::string presetName(PsoPreset preset);              ///< "paper", "constriction", "linear-inertia"
PsoPreset parsePreset(const std::string& name, const std::string& field);

enum class Topology { Global, Ring };
enum class BoundaryRule { Clamp, Reflect };
enum class PsoStatus { Completed, Stalled, Cancelled };
std::string statusName(PsoStatus status);  ///< "completed", "stalled", "cancelled"

struct PsoOptions {
  std::size_t particles = 50;
  /// Iterations including the first evaluation of the initial swarm: particles × iterations
  /// evaluations in all (the paper's 50 × 50 = 2 500 simulations).
  std::size_t iterations = 50;
  double c1 = 1.0;             ///< cognitive coefficient
  double c2 = 1.0;             ///< social coefficient
  double inertia = 1.0;        ///< w at the first iteration
  double inertia_end = 1.0;    ///< w at the last iteration (linear schedule in between)
  double constriction = 1.0;   ///< χ multiplying the whole velocity update
  double velocity_clamp = 0.2; ///< |v_d| ≤ clamp × (upper_d − lower_d); 0 turns the clamp off
  BoundaryRule boundary = BoundaryRule::Clamp;
  Topology topology = Topology::Global;
  std::size_t ring_neighbours = 1;  ///< ring: neighbours on each side
  /// Stop when the best fitness has not improved by more than stall_tolerance (relative) for
  /// stall_iterations iterations in a row; 0 disables.
  std::size_t stall_iterations = 0;
  double stall_tolerance = 1e-6;
  std::uint64_t seed = 1;
  std::size_t threads = 0;  ///< 0: all cores
  /// Points placed in the initial swarm before the random ones (e.g. the current gains).
  std::vector<Point> initial_points;

  static PsoOptions preset(PsoPreset preset);
  /// Throws std::invalid_argument naming the option ("pso.particles: expected …").
  void validate(const Bounds& bounds) const;
};

/// One iteration as the observer sees it and the history keeps it.
struct PsoIteration {
  std::size_t iteration = 0;       ///< 1-based
  std::vector<Point> positions;    ///< every particle's position, evaluated this iteration
  std::vector<double> fitness;     ///< their fitness
  std::vector<Point> personal_best;
  std::vector<double> personal_best_fitness;
  Point global_best;
  double global_best_fitness = 0.0;
  std::optional<double> mean_fitness;  ///< over feasible particles; none when all are infeasible
  double diversity = 0.0;  ///< mean distance of the particles to their centroid, in units of the bounds' ranges
  std::size_t evaluations = 0;  ///< so far
  double elapsed_s = 0.0;
};

struct PsoResult {
  PsoStatus status = PsoStatus::Completed;
  Point best;
  double best_fitness = 0.0;
  std::size_t evaluations = 0;
  std::size_t failed_evaluations = 0;     ///< fitness threw or was NaN: scored +∞
  std::vector<std::string> failure_log;   ///< the first messages of those (at most 20)
  std::vector<PsoIteration> history;
  double elapsed_s = 0.0;
};

using PsoObserver = std::function<void(const PsoIteration&)>;

/// Minimises problem. Options are validated before anything runs. A stop request returns within
/// one fitness evaluation with the best so far and status Cancelled. The observer runs on the
/// calling thread after every iteration. Exceptions of the problem's dimension()/bounds() and of
/// the observer reach the caller.
PsoResult minimise(const Problem& problem, const PsoOptions& options, const PsoObserver& observer = {},
                   std::stop_token stop = {});

}  // namespace wmr
