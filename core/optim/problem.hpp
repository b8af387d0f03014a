#pragma once
// What an optimiser sees of a problem (pagmo's split): a dimension, box bounds and a fitness to
// minimise. The optimiser knows nothing of robots.

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace wmr {

using Point = std::vector<double>;

struct Bounds {
  Point lower, upper;
};

class Problem {
 public:
  virtual ~Problem() = default;
  virtual std::size_t dimension() const = 0;
  virtual Bounds bounds() const = 0;
  /// Fitness of one point (smaller is better). Must be safe to call from several threads at once
  /// when threadSafe() is true. A fitness that throws or returns NaN is scored +∞ by the
  /// optimiser and logged; it does not end the run.
  virtual double fitness(std::span<const double> x) const = 0;
  virtual bool threadSafe() const { return true; }
  /// Scores at or above this mark an infeasible point (e.g. a diverged simulation scored as a
  /// large constant plus a slope): they still rank, but are left out of mean fitness.
  virtual double infeasibleFrom() const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace wmr
