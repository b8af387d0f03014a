#pragma once
// What every optimiser offers, pagmo-style: it sees only a Problem (optim/problem.hpp) and
// knows nothing of robots. run() takes the seed, an observer called after every iteration on the
// calling thread, and a stop token; it returns the best point with one generic record per
// iteration, which is all the tuning record, the window, the reports and the -pso.csv writer
// know of an optimiser. PSO (optim/pso.hpp) is one implementation.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <random>
#include <stop_token>
#include <string>
#include <vector>

#include "optim/problem.hpp"

namespace wmr {

enum class OptimiserStatus { Completed, Stalled, Cancelled };
std::string statusName(OptimiserStatus status);  ///< "completed", "stalled", "cancelled"

/// One iteration as the observer sees it and the history keeps it.
struct OptimiserIteration {
  std::size_t iteration = 0;       ///< 1-based
  std::vector<Point> positions;    ///< every member's position evaluated this iteration (the cloud)
  std::vector<double> fitness;     ///< their fitness
  /// Each member's best so far (PSO: its personal best); empty for an optimiser without one.
  std::vector<Point> personal_best;
  std::vector<double> personal_best_fitness;
  Point global_best;               ///< the best point so far
  double global_best_fitness = 0.0;
  std::optional<double> mean_fitness;  ///< over this iteration's feasible members; none when all are infeasible
  double diversity = 0.0;  ///< mean distance of the members to their centroid, in units of the bounds' ranges
  std::size_t evaluations = 0;  ///< so far
  double elapsed_s = 0.0;
};

struct OptimiserResult {
  OptimiserStatus status = OptimiserStatus::Completed;
  Point best;
  double best_fitness = 0.0;
  std::size_t evaluations = 0;
  std::size_t failed_evaluations = 0;     ///< fitness threw or was NaN: scored +∞
  std::vector<std::string> failure_log;   ///< the first messages of those (at most 20)
  std::vector<OptimiserIteration> history;
  double elapsed_s = 0.0;
};

using IterationObserver = std::function<void(const OptimiserIteration&)>;

class Optimiser {
 public:
  virtual ~Optimiser() = default;
  virtual std::string name() const = 0;
  /// The iterations planned (a stall stop or a stop request may end the run sooner), for progress.
  virtual std::size_t plannedIterations() const = 0;
  /// Minimises problem. Options are validated against the problem before anything runs (throws
  /// std::invalid_argument naming the option). A stop request returns within one fitness
  /// evaluation with the best so far and status Cancelled. The same seed gives the same result,
  /// bit for bit, at any thread count.
  virtual OptimiserResult run(const Problem& problem, std::uint64_t seed, const IterationObserver& observer = {},
                              std::stop_token stop = {}) const = 0;
};

/// Seconds left at this iteration if the rest go as fast as those so far.
double remainingSeconds(const OptimiserIteration& it, std::size_t planned_iterations);

// Pieces any optimiser's run() is made of.

/// Evaluates a batch of points on worker threads (one if the problem is not thread-safe); a
/// fitness that throws or is NaN scores +∞ and is logged; a stop request ends the batch early.
class BatchEvaluator {
 public:
  BatchEvaluator(const Problem& problem, std::size_t threads, std::stop_token stop);
  /// Evaluates every point into out; false if a stop was requested before all were done.
  bool operator()(const std::vector<Point>& points, std::vector<double>& out);
  std::size_t failed() const { return failed_; }
  /// Fitness evaluations done so far, those of a batch a stop cut short included.
  std::size_t evaluated() const { return evaluated_.load(); }
  std::vector<std::string> takeLog() { return std::move(log_); }

 private:
  const Problem& problem_;
  std::size_t threads_;
  std::stop_token stop_;
  std::size_t failed_ = 0;
  std::atomic<std::size_t> evaluated_{0};
  std::vector<std::string> log_;
  std::mutex log_mutex_;
};

/// The problem's bounds; throws std::invalid_argument "<prefix>.bounds: expected N values per side, got M"
/// unless they have the problem's dimension.
Bounds problemBounds(const Problem& problem, const std::string& prefix);

/// The initial population of the PSO and of the pagmo wrappers: the initial points clamped into
/// the box, then uniform points of the box. One draw of rng per member and dimension whatever the
/// initial points, so they do not shift the stream.
std::vector<Point> initialPopulation(const Bounds& bounds, std::size_t members, const std::vector<Point>& initial_points,
                                     std::mt19937_64& rng);

/// Throws std::invalid_argument naming "<prefix>.bounds[d]" or "<prefix>.initial_points[p]" unless
/// the box is finite and non-empty in every dimension and each point has its dimension and is finite.
void validateBoxAndPoints(const Bounds& bounds, const std::vector<Point>& initial_points, const std::string& prefix);

/// The generic record of an iteration: positions and fitness, the best so far, the mean over
/// feasible members (fitness below infeasible_from) and the diversity within the bounds.
OptimiserIteration makeIteration(std::size_t iteration, const std::vector<Point>& positions,
                                 const std::vector<double>& fitness, const Point& best, double best_fitness,
                                 const Bounds& bounds, double infeasible_from);

}  // namespace wmr
