#pragma once
// A hybrid run (MATLAB particleswarm's HybridFcn): a global optimiser spends its share of the
// budget, then a bounded local optimiser of NLopt polishes its best point with the rest
// (docs/model.md §12). The polish is deterministic (only NLopt's derivative-free local methods
// that draw no random numbers), observable (one iteration record per `chunk` simulations,
// numbered on from the global stage's) and stoppable within one simulation. Its simulations run
// one after another on the calling thread: each depends on the last. A method that converges
// before its budget is spent restarts from the best point, so the share is spent as planned.

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "optim/optimiser.hpp"

namespace wmr {

struct PolishMethod {
  std::string name;         ///< "none", "bobyqa", "neldermead", "sbplx", "cobyla"
  std::string description;
};
/// "none" first.
const std::vector<PolishMethod>& polishMethods();
/// Throws std::invalid_argument "FIELD: expected none, bobyqa, … , got 'NAME'".
const PolishMethod& polishMethodNamed(std::string_view name, std::string_view field);

struct PolishOptions {
  std::string method = "none";
  double share = 0.2;          ///< of the whole budget, in [0, 1)
  double initial_step = 0.05;  ///< NLopt's first step, as a fraction of each range
  bool operator==(const PolishOptions&) const = default;
  bool on() const { return method != "none"; }
  /// Throws std::invalid_argument naming "polish", "polish_share" or "polish_step".
  void validate() const;
  /// The simulations the polish gets of a budget: round(share × budget).
  std::size_t evaluations(std::size_t budget) const;
};

class Polished final : public Optimiser {
 public:
  /// global runs first (its own budget, already cut to its share); the polish then has
  /// `evaluations` simulations, reported `chunk` at a time (chunk ≥ 1).
  Polished(std::unique_ptr<Optimiser> global, PolishOptions options, std::size_t evaluations, std::size_t chunk);
  std::string name() const override { return global_->name() + "+" + options_.method; }
  std::size_t plannedIterations() const override;
  /// A cancelled global stage is not polished. The polish starts at the global stage's best and
  /// keeps the better of the two.
  OptimiserResult run(const Problem& problem, std::uint64_t seed, const IterationObserver& observer = {},
                      std::stop_token stop = {}) const override;

 private:
  std::unique_ptr<Optimiser> global_;
  PolishOptions options_;
  std::size_t evaluations_, chunk_;
};

}  // namespace wmr
