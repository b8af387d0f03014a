#include "optim/optimiser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/demand.hpp"
#include "common/value_check.hpp"
#include "optim/parallel_for.hpp"

namespace wmr {

std::string statusName(OptimiserStatus status) {
  switch (status) {
    case OptimiserStatus::Completed: return "completed";
    case OptimiserStatus::Stalled: return "stalled";
    case OptimiserStatus::Cancelled: return "cancelled";
  }
  WMR_DEMAND(false);
  return {};
}

double remainingSeconds(const OptimiserIteration& it, std::size_t planned_iterations) {
  const double done = static_cast<double>(it.iteration);
  return it.elapsed_s / done * (static_cast<double>(planned_iterations) - done);
}

BatchEvaluator::BatchEvaluator(const Problem& problem, std::size_t threads, std::stop_token stop)
    : problem_(problem), threads_(problem.threadSafe() ? threads : 1), stop_(std::move(stop)) {}

bool BatchEvaluator::operator()(const std::vector<Point>& points, std::vector<double>& out) {
  out.assign(points.size(), std::numeric_limits<double>::infinity());
  std::vector<char> done(points.size(), 0);
  parallelFor(points.size(), threads_, [&](std::size_t i) {
    if (stop_.stop_requested()) return;
    double f = std::numeric_limits<double>::infinity();
    std::string failure;
    try {
      f = problem_.fitness(points[i]);
      if (std::isnan(f)) failure = "fitness returned NaN";
    } catch (const InternalError&) {
      throw;  // a bug is not a failed point: it ends the run and is shown as one
    } catch (const std::exception& e) {
      failure = std::string("fitness threw: ") + e.what();
    }
    if (!failure.empty()) {
      f = std::numeric_limits<double>::infinity();
      const std::lock_guard lock(log_mutex_);
      ++failed_;
      if (log_.size() < 20) log_.push_back("particle " + std::to_string(i) + ": " + failure);
    }
    out[i] = f;
    done[i] = 1;
    ++evaluated_;
  });
  return std::all_of(done.begin(), done.end(), [](char c) { return c != 0; });
}

Bounds problemBounds(const Problem& problem, const std::string& prefix) {
  Bounds bounds = problem.bounds();
  const std::size_t dim = problem.dimension();
  if (bounds.lower.size() != dim || bounds.upper.size() != dim)
    throw std::invalid_argument(prefix + ".bounds: expected " + std::to_string(dim) + " values per side, got " +
                                std::to_string(bounds.lower.size()));
  return bounds;
}

std::vector<Point> initialPopulation(const Bounds& bounds, std::size_t members, const std::vector<Point>& initial_points,
                                     std::mt19937_64& rng) {
  const std::size_t dim = bounds.lower.size();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point> x(members, Point(dim));
  for (std::size_t i = 0; i < members; ++i)
    for (std::size_t d = 0; d < dim; ++d) {
      const double r = unit(rng);  // drawn for every member, so the initial points do not shift the stream
      x[i][d] = i < initial_points.size() ? std::clamp(initial_points[i][d], bounds.lower[d], bounds.upper[d])
                                          : bounds.lower[d] + r * (bounds.upper[d] - bounds.lower[d]);
    }
  return x;
}

void validateBoxAndPoints(const Bounds& bounds, const std::vector<Point>& initial_points, const std::string& prefix) {
  if (bounds.lower.size() != bounds.upper.size() || bounds.lower.empty())
    throwInvalid(prefix + ".bounds", "lower and upper of the problem's dimension", std::to_string(bounds.lower.size()));
  for (std::size_t d = 0; d < bounds.lower.size(); ++d) {
    const std::string field = prefix + ".bounds[" + std::to_string(d) + "]";
    requireFinite(field + ".lower", bounds.lower[d]);
    requireFinite(field + ".upper", bounds.upper[d]);
    if (!(bounds.lower[d] < bounds.upper[d]))
      throwInvalid(field, "lower < upper", formatNumber(bounds.lower[d]) + " >= " + formatNumber(bounds.upper[d]));
  }
  for (std::size_t p = 0; p < initial_points.size(); ++p) {
    const std::string field = prefix + ".initial_points[" + std::to_string(p) + "]";
    if (initial_points[p].size() != bounds.lower.size())
      throwInvalid(field, std::to_string(bounds.lower.size()) + " values", std::to_string(initial_points[p].size()));
    for (double v : initial_points[p]) requireFinite(field, v);
  }
}

namespace {

double diversityOf(const std::vector<Point>& x, const Bounds& b) {
  const std::size_t n = x.size(), dim = b.lower.size();
  Point centroid(dim, 0.0);
  for (const Point& p : x)
    for (std::size_t d = 0; d < dim; ++d) centroid[d] += (p[d] - b.lower[d]) / (b.upper[d] - b.lower[d]);
  for (double& c : centroid) c /= static_cast<double>(n);
  double sum = 0.0;
  for (const Point& p : x) {
    double sq = 0.0;
    for (std::size_t d = 0; d < dim; ++d) {
      const double u = (p[d] - b.lower[d]) / (b.upper[d] - b.lower[d]) - centroid[d];
      sq += u * u;
    }
    sum += std::sqrt(sq);
  }
  return sum / static_cast<double>(n);
}

}  // namespace

OptimiserIteration makeIteration(std::size_t iteration, const std::vector<Point>& positions,
                                 const std::vector<double>& fitness, const Point& best, double best_fitness,
                                 const Bounds& bounds, double infeasible_from) {
  OptimiserIteration rec;
  rec.iteration = iteration;
  rec.positions = positions;
  rec.fitness = fitness;
  rec.global_best = best;
  rec.global_best_fitness = best_fitness;
  double sum = 0.0;
  std::size_t feasible = 0;
  for (double value : fitness)
    if (value < infeasible_from) {
      sum += value;
      ++feasible;
    }
  if (feasible > 0) rec.mean_fitness = sum / static_cast<double>(feasible);
  rec.diversity = diversityOf(positions, bounds);
  return rec;
}

}  // namespace wmr
