#include "optim/polish.hpp"

#include <chrono>
#include <climits>
#include <exception>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlopt.hpp>

#include "common/value_check.hpp"

namespace wmr {

namespace {

struct MethodEntry {
  PolishMethod method;
  nlopt::algorithm algorithm;
};

const std::vector<MethodEntry>& methodTable() {
  // Only NLopt's local derivative-free methods that draw no random numbers (PRAXIS does, from
  // NLopt's process-wide generator, so it is left out).
  static const std::vector<MethodEntry> table = {
      {{"none", "no polish: the global optimiser spends the whole budget"}, nlopt::LN_BOBYQA},
      {{"bobyqa", "NLopt's BOBYQA (Powell): quadratic models in a trust region, bounded"}, nlopt::LN_BOBYQA},
      {{"neldermead", "NLopt's Nelder-Mead simplex, bounded"}, nlopt::LN_NELDERMEAD},
      {{"sbplx", "NLopt's Subplex (Rowan): Nelder-Mead on subspaces, bounded"}, nlopt::LN_SBPLX},
      {{"cobyla", "NLopt's COBYLA (Powell): linear models in a trust region, bounded"}, nlopt::LN_COBYLA},
  };
  return table;
}

}  // namespace

const std::vector<PolishMethod>& polishMethods() {
  static const std::vector<PolishMethod> all = [] {
    std::vector<PolishMethod> out;
    for (const MethodEntry& e : methodTable()) out.push_back(e.method);
    return out;
  }();
  return all;
}

const PolishMethod& polishMethodNamed(std::string_view name, std::string_view field) {
  return entryNamed(polishMethods(), name, field);
}

void PolishOptions::validate() const {
  (void)polishMethodNamed(method, "polish");
  if (!std::isfinite(share) || share < 0.0 || share >= 1.0)
    throwInvalid("polish_share", "a fraction of the budget in [0, 1)", formatNumber(share));
  // BOBYQA refuses a first step of half the range or more; no method needs one.
  if (!std::isfinite(initial_step) || initial_step <= 0.0 || initial_step >= 0.5)
    throwInvalid("polish_step", "a fraction of each range in (0, 0.5)", formatNumber(initial_step));
}

std::size_t PolishOptions::evaluations(std::size_t budget) const {
  return on() ? static_cast<std::size_t>(std::llround(share * static_cast<double>(budget))) : 0;
}

Polished::Polished(std::unique_ptr<Optimiser> global, PolishOptions options, std::size_t evaluations, std::size_t chunk)
    : global_(std::move(global)), options_(std::move(options)), evaluations_(evaluations), chunk_(std::max<std::size_t>(chunk, 1)) {
  options_.validate();
}

std::size_t Polished::plannedIterations() const {
  return global_->plannedIterations() + (evaluations_ + chunk_ - 1) / chunk_;
}

OptimiserResult Polished::run(const Problem& problem, std::uint64_t seed, const IterationObserver& observer,
                              std::stop_token stop) const {
  OptimiserResult result = global_->run(problem, seed, observer, stop);
  if (result.status == OptimiserStatus::Cancelled || evaluations_ == 0 || result.best.empty()) return result;

  const auto start = std::chrono::steady_clock::now();
  const double global_elapsed = result.elapsed_s;
  const auto elapsed = [&] {
    return global_elapsed + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const Bounds bounds = problem.bounds();
  const std::size_t dim = bounds.lower.size();
  const double infeasible = problem.infeasibleFrom();
  BatchEvaluator evaluate(problem, 1, stop);
  std::vector<Point> chunk_x;
  std::vector<double> chunk_f;
  bool cancelled = false;
  const auto spent = [&] { return evaluate.evaluated(); };  // the polish's simulations so far
  std::exception_ptr failure;  // an exception of the problem's bounds or the observer, for the caller

  const auto flush = [&] {
    if (chunk_x.empty()) return;
    OptimiserIteration it = makeIteration(result.history.size() + 1, chunk_x, chunk_f, result.best,
                                          result.best_fitness, bounds, infeasible);
    it.evaluations = result.evaluations;
    it.elapsed_s = elapsed();
    result.history.push_back(std::move(it));
    chunk_x.clear();
    chunk_f.clear();
    if (observer) observer(result.history.back());
  };

  struct Context {
    const std::function<double(const std::vector<double>&)>* objective;
  };
  const std::function<double(const std::vector<double>&)> objective = [&](const std::vector<double>& x) {
    if (spent() >= evaluations_) throw nlopt::forced_stop();
    std::vector<double> out;
    if (!evaluate({x}, out)) {
      cancelled = true;
      throw nlopt::forced_stop();
    }
    ++result.evaluations;
    const double f = out.front();
    if (f < result.best_fitness) {
      result.best = x;
      result.best_fitness = f;
    }
    chunk_x.push_back(x);
    chunk_f.push_back(f);
    if (chunk_x.size() == chunk_) {
      try {
        flush();
      } catch (...) {  // NLopt would turn it into "nlopt failure": keep it and stop the polish
        failure = std::current_exception();
        throw nlopt::forced_stop();
      }
    }
    // The local methods need finite values; a failed simulation is the worst there is.
    return std::isfinite(f) ? f : std::numeric_limits<double>::max();
  };
  Context context{&objective};

  nlopt::algorithm algorithm = nlopt::LN_BOBYQA;
  for (const auto& e : methodTable())
    if (e.method.name == options_.method) algorithm = e.algorithm;
  nlopt::opt opt(algorithm, static_cast<unsigned>(dim));
  opt.set_lower_bounds(bounds.lower);
  opt.set_upper_bounds(bounds.upper);
  std::vector<double> step(dim);
  for (std::size_t d = 0; d < dim; ++d) step[d] = options_.initial_step * (bounds.upper[d] - bounds.lower[d]);
  opt.set_initial_step(step);
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* data) {
        return (*static_cast<Context*>(data)->objective)(x);
      },
      &context);
  // A local method that converges (or gives up on round-off) before its budget is spent starts
  // again from the best point with its first step, until the budget is spent: the polish's share
  // is spent as planned, and a simplex that collapsed early gets a fresh one.
  while (!cancelled && spent() < evaluations_) {
    const std::size_t before = spent();
    opt.set_maxeval(static_cast<int>(std::min<std::size_t>(evaluations_ - spent(), INT_MAX)));
    std::vector<double> x = result.best;
    for (std::size_t d = 0; d < dim; ++d) x[d] = std::clamp(x[d], bounds.lower[d], bounds.upper[d]);
    double fx = 0.0;
    try {
      (void)opt.optimize(x, fx);
    } catch (const nlopt::forced_stop&) {
      // The budget, a stop request or an observer's exception (rethrown below).
    } catch (const nlopt::roundoff_limited&) {
      // NLopt gave up on round-off: the best point so far stands, and the loop starts again.
    }
    if (failure) std::rethrow_exception(failure);
    if (spent() == before) break;  // a method that can make no step from here
  }
  flush();
  result.failed_evaluations += evaluate.failed();
  for (std::string& line : evaluate.takeLog())
    if (result.failure_log.size() < 20) result.failure_log.push_back("polish " + line);
  if (cancelled) result.status = OptimiserStatus::Cancelled;
  result.elapsed_s = elapsed();
  return result;
}

}  // namespace wmr
