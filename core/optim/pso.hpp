#pragma once
// Particle Swarm Optimisation, the paper's section 4, eq. (40-41), per particle i and dimension d:
//   v ← χ (w v + c1 r1 (p_best − x) + c2 r2 (g_best − x)),   x ← x + v
// with r1, r2 ~ U[0, 1] drawn afresh for every particle and dimension. The paper's preset is
// χ = 1, w = 1, c1 = c2 = 1, 50 particles, 50 iterations. docs/model.md §5 Choice: a velocity clamp
// (default 20 % of each range), box bounds and a boundary rule (clamp and zero that velocity).
//
// Deterministic: every random number comes from one generator seeded by run()'s `seed`, drawn on the
// calling thread in a fixed order (initial positions particle by particle, then per iteration r1,
// r2 per particle and dimension). Fitness evaluations of one iteration run in parallel and land
// in their particle's slot, so the result is bit-identical for any thread count.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "optim/optimiser.hpp"
#include "optim/problem.hpp"

namespace wmr {

enum class PsoPreset { Paper, Constriction, LinearInertia };
struct PsoPresetEntry {
  PsoPreset preset;
  std::string_view name;
  std::string_view description;
};
/// Every preset, the paper's first: the one list the CLI's help, the window and the files use.
inline constexpr std::array<PsoPresetEntry, 3> kPsoPresets = {{
    {PsoPreset::Paper, "paper", "the paper's: 50 x 50, c1 = c2 = 1, w = 1"},
    {PsoPreset::Constriction, "constriction", "Clerc & Kennedy: chi = 0.7298, c1 = c2 = 2.05"},
    {PsoPreset::LinearInertia, "linear-inertia", "Shi & Eberhart: w from 0.9 to 0.4, c1 = c2 = 2"},
}};
std::string presetName(PsoPreset preset);  ///< "paper", "constriction", "linear-inertia"
/// Throws std::invalid_argument "FIELD: expected paper, constriction or linear-inertia, got 'NAME'".
PsoPreset parsePreset(const std::string& name, const std::string& field);

enum class Topology { Global, Ring };
enum class BoundaryRule { Clamp, Reflect };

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
  std::size_t threads = 0;  ///< 0: all cores
  /// Points placed in the initial swarm before the random ones (e.g. the current gains).
  std::vector<Point> initial_points;

  static PsoOptions preset(PsoPreset preset);
  bool operator==(const PsoOptions&) const = default;
  /// Throws std::invalid_argument naming the option ("pso.particles: expected …").
  void validate(const Bounds& bounds) const;
};

/// The swarm of eq. (40-41) with these options.
class Pso final : public Optimiser {
 public:
  explicit Pso(PsoOptions options);
  std::string name() const override { return "pso"; }
  std::size_t plannedIterations() const override { return options_.iterations; }
  /// The observer runs on the calling thread after every iteration. Exceptions of the problem's
  /// dimension()/bounds() and of the observer reach the caller.
  OptimiserResult run(const Problem& problem, std::uint64_t seed, const IterationObserver& observer = {},
                      std::stop_token stop = {}) const override;
  const PsoOptions& options() const { return options_; }

 private:
  PsoOptions options_;
};

}  // namespace wmr
