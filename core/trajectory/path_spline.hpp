#pragma once
// A planar quintic B-spline P(p) = (x(p), y(p)) over a parameter p in [p_begin, p_end] (arc length
// or time), fitted through points or to them by least squares, with its derivatives up to the
// third (docs/model.md §13). The basis functions, their derivatives and the evaluation are Eigen's
// Splines module's (unsupported/Eigen/Splines); the fits solve their banded systems sparse.

#include <Eigen/Core>
#include <span>
#include <stdexcept>
#include <vector>

#include <unsupported/Eigen/Splines>

namespace wmr {

/// A fit whose system could not be solved (points too close together for double precision).
struct SplineFitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class PathSpline {
 public:
  static constexpr int kDegree = 5;  ///< quintic: C⁴ at simple knots, so P''' is continuous
  using Point = Eigen::Vector2d;

  /// P and its first three derivatives with respect to p.
  struct Derivatives {
    Point p, d1, d2, d3;
  };

  PathSpline() = default;  ///< empty: valid() is false

  /// Through every point at its parameter (strictly increasing, at least kDegree + 1 of them),
  /// knots by averaging the parameters (Piegl and Tiller, The NURBS Book, §9.2.1), or with end
  /// tangents given (dP/dp at the first and the last point), knots as Eigen's
  /// KnotAveragingWithDerivatives places them and the tangent rows as its
  /// InterpolateWithDerivatives writes them. Throws SplineFitError if the system is singular.
  static PathSpline interpolate(std::span<const double> params, std::span<const Point> points);
  static PathSpline interpolate(std::span<const double> params, std::span<const Point> points, const Point& start_tangent,
                                const Point& end_tangent);

  /// The least-squares fit to the points with knots every `spacing` in p (clamped ends): a
  /// regression spline, smoother the longer the spacing. Returns an empty spline (valid() false)
  /// and sets *gap to where a knot span lacks the points a fit needs (Schoenberg-Whitney); throws
  /// SplineFitError if the normal equations cannot be solved all the same.
  static PathSpline leastSquares(std::span<const double> params, std::span<const Point> points, double spacing,
                                 double* gap);

  bool valid() const { return end_ > begin_; }
  double begin() const { return begin_; }
  double end() const { return end_; }
  /// p is clamped to [begin(), end()].
  Derivatives at(double p) const;
  Point point(double p) const { return at(p).p; }
  /// The knots in p, each once (the ends included), for continuity checks.
  std::vector<double> distinctKnots() const;
  /// ∫ |P'(q)| dq from a to b (Gauss-Legendre, exact to ~1e-13 relative on these curves).
  double arcLength(double a, double b) const;
  /// The same by one four-point Gauss-Legendre rule: for a piece much shorter than a knot span.
  double arcLengthPiece(double a, double b) const;

 private:
  using Spline = Eigen::Spline<double, 2, kDegree>;
  PathSpline(Spline spline, double begin, double end);
  static PathSpline solve(std::span<const double> params, std::span<const Point> points, const Point* start_tangent,
                          const Point* end_tangent);
  Spline spline_;
  double begin_ = 0.0, end_ = 0.0;  // p of u = 0 and u = 1
  std::vector<double> knots_;       // distinctKnots()
};

}  // namespace wmr
