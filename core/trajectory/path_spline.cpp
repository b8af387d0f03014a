#include "trajectory/path_spline.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/demand.hpp"

namespace wmr {

namespace {

constexpr int p = PathSpline::kDegree;
using Knots = Eigen::Array<double, 1, Eigen::Dynamic>;
using Controls = Eigen::Matrix<double, 2, Eigen::Dynamic>;
using SplineType = Eigen::Spline<double, 2, PathSpline::kDegree>;

// The eight-point Gauss-Legendre rule on [-1, 1]: nodes ±x_i, weights w_i.
constexpr double kGaussX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr double kGaussW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

/// One row of a collocation or design matrix: the degree + 1 basis functions that are not zero
/// at u, from column span − degree on.
void addRow(std::vector<Eigen::Triplet<double>>& entries, Eigen::Index row, double u, const Knots& knots) {
  const Eigen::Index span = SplineType::Span(u, p, knots);
  const auto basis = SplineType::BasisFunctions(u, p, knots);
  for (int k = 0; k <= p; ++k)
    if (basis(k) != 0.0) entries.emplace_back(row, span - p + k, basis(k));
}

}  // namespace

PathSpline PathSpline::interpolate(std::span<const double> params, std::span<const Point> points) {
  return solve(params, points, nullptr, nullptr);
}

PathSpline PathSpline::interpolate(std::span<const double> params, std::span<const Point> points,
                                   const Point& start_tangent, const Point& end_tangent) {
  return solve(params, points, &start_tangent, &end_tangent);
}

PathSpline PathSpline::solve(std::span<const double> params, std::span<const Point> points, const Point* start_tangent,
                             const Point* end_tangent) {
  WMR_DEMAND(params.size() == points.size() && points.size() >= static_cast<std::size_t>(p + 1));
  WMR_DEMAND((start_tangent == nullptr) == (end_tangent == nullptr));
  const bool tangents = start_tangent != nullptr;
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  const Eigen::Index size = n + (tangents ? 2 : 0);  // control points
  const double begin = params.front(), range = params.back() - params.front();
  WMR_DEMAND(range > 0.0);
  Knots u(n);
  for (Eigen::Index i = 0; i < n; ++i) u(i) = (params[static_cast<std::size_t>(i)] - begin) / range;
  u(n - 1) = 1.0;
  Knots knots;
  if (tangents) {
    // What Eigen's KnotAveragingWithDerivatives gives for derivatives at both ends, written out:
    // its general loop is quadratic in the points (3.4 s for 80 000), this is linear.
    knots.resize(n + 2 + p + 1);
    knots.head(p + 1).setZero();
    knots.tail(p + 1).setOnes();
    for (Eigen::Index i = 0; i <= n - p; ++i) knots(p + 1 + i) = u.segment(i, p).mean();
  } else {
    Eigen::KnotAveraging(u, p, knots);
  }
  // The collocation matrix, banded: the clamped ends give the first and last rows as unit rows
  // (as Eigen's SplineFitting::Interpolate sets them); a sparse LU keeps a long path cheap. A
  // clamped spline's end tangent is p/(u_{p+1} - u_0) (c_1 - c_0): the tangent rows.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs(size, 2);
  Eigen::Index row = 0;
  entries.emplace_back(row, 0, 1.0);
  rhs.row(row++) = points.front().transpose();
  if (tangents) {
    entries.emplace_back(row, 0, -1.0);
    entries.emplace_back(row, 1, 1.0);
    rhs.row(row++) = ((knots(p + 1) - knots(0)) / p * range) * start_tangent->transpose();
  }
  for (Eigen::Index i = 1; i < n - 1; ++i) {
    addRow(entries, row, u(i), knots);
    rhs.row(row++) = points[static_cast<std::size_t>(i)].transpose();
  }
  if (tangents) {
    entries.emplace_back(row, size - 2, -1.0);
    entries.emplace_back(row, size - 1, 1.0);
    rhs.row(row++) = ((knots(knots.size() - 1) - knots(knots.size() - p - 2)) / p * range) * end_tangent->transpose();
  }
  entries.emplace_back(row, size - 1, 1.0);
  rhs.row(row++) = points.back().transpose();
  WMR_DEMAND(row == size);
  Eigen::SparseMatrix<double> a(size, size);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  if (lu.info() != Eigen::Success) throw SplineFitError("PathSpline::interpolate: singular collocation matrix");
  const Eigen::MatrixX2d c = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !c.allFinite()) throw SplineFitError("PathSpline::interpolate: no solution");
  return PathSpline(SplineType(knots, Controls(c.transpose())), begin, params.back());
}

PathSpline PathSpline::leastSquares(std::span<const double> params, std::span<const Point> points, double spacing,
                                    double* gap) {
  WMR_DEMAND(params.size() == points.size() && !points.empty() && spacing > 0.0 && gap != nullptr);
  const double begin = params.front(), range = params.back() - params.front();
  WMR_DEMAND(range > 0.0);
  // Interior knots every `spacing` (evenly spread over the whole range, so the last span is not
  // a sliver), each end p + 1 times.
  const auto n = static_cast<Eigen::Index>(points.size());
  const double wanted = std::max(1.0, std::round(range / spacing));
  if (!(wanted + p <= static_cast<double>(n))) {  // more basis functions than points: never solvable
    *gap = begin;
    return {};
  }
  const auto spans = static_cast<Eigen::Index>(wanted);
  const Eigen::Index controls = spans + p;
  Knots knots(controls + p + 1);
  knots.head(p + 1).setZero();
  knots.tail(p + 1).setOnes();
  for (Eigen::Index j = 1; j < spans; ++j) knots(p + j) = static_cast<double>(j) / static_cast<double>(spans);
  Knots u(n);
  for (Eigen::Index i = 0; i < n; ++i) u(i) = (params[static_cast<std::size_t>(i)] - begin) / range;
  u(n - 1) = 1.0;
  // Schoenberg-Whitney: the fit is unique when each basis function N_j can be matched with a
  // point of its own, in order, inside its support (knots j … j + p + 1; the clamped ends count).
  Eigen::Index next = 0;
  for (Eigen::Index j = 0; j < controls; ++j) {
    const double lo = knots(j), hi = knots(j + p + 1);
    while (next < n && !(u(next) > lo || (j == 0 && u(next) >= lo))) ++next;
    if (next >= n || !(u(next) < hi || (j == controls - 1 && u(next) <= hi))) {
      *gap = begin + range * std::min(1.0, lo);
      return {};
    }
    ++next;
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index i = 0; i < n; ++i) addRow(entries, i, u(i), knots);
  Eigen::SparseMatrix<double> a(n, controls);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::MatrixX2d rhs(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) rhs.row(i) = points[static_cast<std::size_t>(i)].transpose();
  const Eigen::SparseMatrix<double> normal = a.transpose() * a;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
  if (ldlt.info() != Eigen::Success) throw SplineFitError("PathSpline::leastSquares: singular normal equations");
  const Eigen::MatrixX2d c = ldlt.solve(a.transpose() * rhs);
  if (ldlt.info() != Eigen::Success || !c.allFinite()) throw SplineFitError("PathSpline::leastSquares: no solution");
  return PathSpline(SplineType(knots, Controls(c.transpose())), begin, params.back());
}

PathSpline::Derivatives PathSpline::at(double param) const {
  WMR_DEMAND(valid());
  const double range = end_ - begin_;
  const double u = std::clamp((param - begin_) / range, 0.0, 1.0);
  const auto d = spline_.derivatives<3>(u);
  const double s = 1.0 / range;  // du/dp
  return {d.col(0), d.col(1) * s, d.col(2) * (s * s), d.col(3) * (s * s * s)};
}

PathSpline::PathSpline(Spline spline, double begin, double end) : spline_(std::move(spline)), begin_(begin), end_(end) {
  const double range = end_ - begin_;
  for (Eigen::Index i = 0; i < spline_.knots().size(); ++i) {
    const double k = begin_ + range * spline_.knots()(i);
    if (knots_.empty() || k > knots_.back()) knots_.push_back(k);
  }
}

std::vector<double> PathSpline::distinctKnots() const { return knots_; }

double PathSpline::arcLengthPiece(double a, double b) const {
  // The four-point Gauss-Legendre rule on [-1, 1]: nodes ±x_i, weights w_i.
  constexpr double kX[2] = {0.3399810435848563, 0.8611363115940526};
  constexpr double kW[2] = {0.6521451548625461, 0.3478548451374538};
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int k = 0; k < 2; ++k) sum += kW[k] * (at(mid - half * kX[k]).d1.norm() + at(mid + half * kX[k]).d1.norm());
  return sum * half;
}

namespace {
double gaussEight(const PathSpline& s, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
    sum += kGaussW[k] * (s.at(mid - half * kGaussX[k]).d1.norm() + s.at(mid + half * kGaussX[k]).d1.norm());
  return sum * half;
}
}  // namespace

double PathSpline::arcLength(double a, double b) const {
  // Gauss-Legendre on quarters of each knot span met: |P'| is smooth between knots.
  const double lo = std::min(a, b), hi = std::max(a, b);
  double total = 0.0;
  auto it = std::upper_bound(knots_.begin(), knots_.end(), lo);
  double x = lo;
  while (x < hi) {
    const double knot = it == knots_.end() ? hi : std::min(*it, hi);
    for (int q = 0; q < 4; ++q) total += gaussEight(*this, x + (knot - x) * q / 4.0, x + (knot - x) * (q + 1) / 4.0);
    x = knot;
    if (it != knots_.end()) ++it;
  }
  return b >= a ? total : -total;
}

}  // namespace wmr
