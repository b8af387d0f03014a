// A user's own paths (docs/model.md §13): the quintic spline's derivatives and continuity, the
// references built on it, the speed profile, the 36-waypoint circle against the paper's circle,
// and every check on the points.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

#include "scenario/registry.hpp"
#include "support/paper_cases.hpp"
#include "trajectory/circle.hpp"
#include "trajectory/path_spline.hpp"
#include "trajectory/user_path.hpp"

namespace wmr {
namespace {

using Point = PathSpline::Point;

std::vector<PathPoint> xyPoints(std::initializer_list<std::pair<double, double>> list) {
  std::vector<PathPoint> out;
  for (const auto& [x, y] : list) out.push_back({0.0, x, y});
  return out;
}

/// Waypoints of the corridor the registry ships as the default path.
std::vector<PathPoint> corridor() { return builtinRegistry().trajectory("waypoints", "t")->default_points; }

PathSpline throughPoints(const std::vector<double>& params, const std::vector<Point>& points) {
  return PathSpline::interpolate(params, points);
}

/// |a − b| within `rel` of `scale` in each coordinate.
void expectNear(const Point& a, const Point& b, double scale, double rel, const std::string& what) {
  EXPECT_NEAR(a.x(), b.x(), rel * scale) << what;
  EXPECT_NEAR(a.y(), b.y(), rel * scale) << what;
}

/// Each derivative against the central difference of the one below it (h² error: to 1e-6 of the
/// derivative's own scale over the curve).
void expectDerivativesMatchDifferences(const PathSpline& s) {
  const double range = s.end() - s.begin(), h = 1e-5 * range;
  double scale[3] = {0, 0, 0};
  for (int k = 0; k <= 200; ++k) {
    const PathSpline::Derivatives d = s.at(s.begin() + range * k / 200.0);
    scale[0] = std::max(scale[0], d.d1.norm());
    scale[1] = std::max(scale[1], d.d2.norm());
    scale[2] = std::max(scale[2], d.d3.norm());
  }
  for (int k = 1; k < 97; ++k) {
    const double p = s.begin() + range * k / 97.0;  // not on a knot
    const PathSpline::Derivatives lo = s.at(p - h), mid = s.at(p), hi = s.at(p + h);
    expectNear(mid.d1, (hi.p - lo.p) / (2 * h), scale[0], 1e-6, "P' at " + std::to_string(p));
    expectNear(mid.d2, (hi.d1 - lo.d1) / (2 * h), scale[1], 1e-6, "P'' at " + std::to_string(p));
    expectNear(mid.d3, (hi.d2 - lo.d2) / (2 * h), scale[2], 1e-6, "P''' at " + std::to_string(p));
  }
}

TEST(PathSplineTest, InterpolatesItsPointsAndItsDerivativesAreThoseOfTheCurve) {
  std::vector<double> u;
  std::vector<Point> pts;
  for (int i = 0; i < 12; ++i) {
    u.push_back(0.5 * i + 0.1 * std::sin(i));
    pts.emplace_back(std::cos(0.7 * i) + 0.1 * i, std::sin(1.3 * i));
  }
  const PathSpline s = throughPoints(u, pts);
  for (std::size_t i = 0; i < u.size(); ++i) expectNear(s.point(u[i]), pts[i], 1.0, 1e-12, "point " + std::to_string(i));
  expectDerivativesMatchDifferences(s);
}

TEST(PathSplineTest, EndTangentsAreThoseGivenAndTheKnotsEigensForThem) {
  std::vector<double> u;
  std::vector<Point> pts;
  for (int i = 0; i < 11; ++i) {
    u.push_back(i + 0.3 * std::sin(i));
    pts.emplace_back(0.2 * i, std::cos(0.5 * i));
  }
  const Point t0(1.0, 0.5), t1(-0.3, 2.0);
  const PathSpline s = PathSpline::interpolate(u, pts, t0, t1);
  expectNear(s.at(u.front()).d1, t0, 1.0, 1e-12, "start tangent");
  expectNear(s.at(u.back()).d1, t1, 1.0, 1e-12, "end tangent");
  for (std::size_t i = 0; i < u.size(); ++i) expectNear(s.point(u[i]), pts[i], 1.0, 1e-12, "point " + std::to_string(i));
  // The knots written out are those of Eigen's KnotAveragingWithDerivatives (which is quadratic).
  Eigen::Array<double, 1, Eigen::Dynamic> params(static_cast<Eigen::Index>(u.size())), knots;
  for (std::size_t i = 0; i < u.size(); ++i) params(static_cast<Eigen::Index>(i)) = (u[i] - u.front()) / (u.back() - u.front());
  Eigen::KnotAveragingWithDerivatives(params, PathSpline::kDegree, Eigen::Array<Eigen::Index, 1, 2>(0, 10), knots);
  std::vector<double> eigen;
  for (Eigen::Index i = 0; i < knots.size(); ++i) {
    const double k = u.front() + (u.back() - u.front()) * knots(i);
    if (eigen.empty() || k > eigen.back()) eigen.push_back(k);
  }
  const std::vector<double> ours = s.distinctKnots();
  ASSERT_EQ(ours.size(), eigen.size());
  for (std::size_t i = 0; i < ours.size(); ++i) EXPECT_NEAR(ours[i], eigen[i], 1e-12) << i;
}

TEST(PathSplineTest, IsContinuousToTheThirdDerivativeAtEveryKnot) {
  std::vector<double> u;
  std::vector<Point> pts;
  for (int i = 0; i < 15; ++i) {
    u.push_back(i * 1.0 + (i % 3) * 0.3);
    pts.emplace_back(i * 0.2, (i % 2 ? 0.3 : -0.2) + 0.05 * i);
  }
  const PathSpline s = throughPoints(u, pts);
  const std::vector<double> knots = s.distinctKnots();
  ASSERT_GT(knots.size(), 6u);
  for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
    const double eps = 1e-9;
    const PathSpline::Derivatives l = s.at(knots[k] - eps), r = s.at(knots[k] + eps);
    // Across 2 ε a continuous derivative moves by about 2 ε times the next one; a jump of the
    // third derivative (a C² spline) would be of the order of the third derivative itself.
    const double d3 = std::max(l.d3.norm(), 1.0);
    expectNear(l.d1, r.d1, 1.0, 1e-7, "P' at knot " + std::to_string(k));
    expectNear(l.d2, r.d2, 1.0, 1e-7, "P'' at knot " + std::to_string(k));
    expectNear(l.d3, r.d3, d3, 1e-6, "P''' at knot " + std::to_string(k));
  }
}

TEST(PathSplineTest, LeastSquaresSmoothsNoiseAndKeepsTheShape) {
  std::vector<double> t;
  std::vector<Point> noisy, clean;
  for (int i = 0; i <= 400; ++i) {
    const double ti = 0.05 * i;
    t.push_back(ti);
    clean.emplace_back(std::cos(0.3 * ti), std::sin(0.3 * ti));
    const double n = 0.002 * std::sin(37.0 * i) ;  // deterministic "noise"
    noisy.emplace_back(clean.back().x() + n, clean.back().y() - n);
  }
  double gap = -1.0;
  const PathSpline s = PathSpline::leastSquares(t, noisy, 1.0, &gap);
  ASSERT_TRUE(s.valid());
  double fit = 0.0, noise = 0.0;  // sums of squares: the fit's error, and the noise's
  for (std::size_t i = 0; i < t.size(); ++i) {
    fit += (s.point(t[i]) - clean[i]).squaredNorm();
    noise += (noisy[i] - clean[i]).squaredNorm();
  }
  EXPECT_LT(fit, 0.1 * noise);  // the fit is closer to the clean curve than the samples are, by √10
  expectDerivativesMatchDifferences(s);
  // A spacing shorter than the samples' leaves knot spans empty: refused, with where.
  const PathSpline bad = PathSpline::leastSquares(t, noisy, 0.01, &gap);
  EXPECT_FALSE(bad.valid());
  EXPECT_GE(gap, 0.0);
}

/// The reference's rates against central differences of its own pose and speeds.
void expectRatesMatchDifferences(const Trajectory& r, double t0, double t1, const std::string& what) {
  const double h = 1e-5;
  for (int k = 0; k <= 60; ++k) {
    const double t = t0 + (t1 - t0) * k / 60.0;
    const ReferenceSample lo = r.at(t - h), s = r.at(t), hi = r.at(t + h);
    const std::string at = what + " at t = " + std::to_string(t);
    const double xd = (hi.x - lo.x) / (2 * h), yd = (hi.y - lo.y) / (2 * h);
    EXPECT_NEAR(s.v, std::hypot(xd, yd), 1e-6 * std::max(1.0, s.v)) << at;
    if (s.v > 1e-3) {
      EXPECT_NEAR(std::atan2(yd, xd), std::remainder(s.theta, 2 * std::numbers::pi), 1e-5) << at;
    }
    EXPECT_NEAR(s.omega, (hi.theta - lo.theta) / (2 * h), 1e-6 * std::max(1.0, std::abs(s.omega))) << at;
    EXPECT_NEAR(s.v_dot, (hi.v - lo.v) / (2 * h), 1e-6) << at;
    EXPECT_NEAR(s.omega_dot, (hi.omega - lo.omega) / (2 * h), 1e-5 * std::max(1.0, std::abs(s.omega_dot))) << at;
  }
}

TEST(WaypointPathTest, AnOpenPathGoesFromRestToRestThroughItsWaypointsAtConstantSpeed) {
  const std::vector<PathPoint> p = corridor();
  const WaypointPath path(p, false, 0.1, 0.05);
  const SpeedProfile& profile = path.profile();
  // The ends: at the first and the last waypoint, at rest, heading along the path.
  const ReferenceSample start = path.at(0.0), end = path.at(profile.endTime() + 5.0);
  EXPECT_NEAR(start.x, p.front().x, 1e-12);
  EXPECT_NEAR(start.y, p.front().y, 1e-12);
  EXPECT_EQ(start.v, 0.0);
  EXPECT_NEAR(start.theta, 0.0, 1e-3);  // the corridor starts along +x
  EXPECT_NEAR(end.x, p.back().x, 1e-9);
  EXPECT_NEAR(end.y, p.back().y, 1e-9);
  EXPECT_EQ(end.v, 0.0);
  EXPECT_EQ(end.omega, 0.0);
  // Every waypoint is on the path, at its arc length.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s = path.waypointArcLengths()[i];
    // Find the time the profile reaches s (it is monotone) by bisection.
    double lo = 0.0, hi = profile.endTime();
    for (int k = 0; k < 80; ++k) (profile.at(0.5 * (lo + hi)).s < s ? lo : hi) = 0.5 * (lo + hi);
    const ReferenceSample r = path.at(0.5 * (lo + hi));
    EXPECT_NEAR(r.x, p[i].x, 1e-9) << i;
    EXPECT_NEAR(r.y, p[i].y, 1e-9) << i;
  }
  // Cruising: the speed is the one asked for (arc-length parametrisation), and no ramp exceeds
  // the acceleration limit.
  double peak_accel = 0.0;
  for (double t = 0.0; t < profile.endTime(); t += 0.01) {
    const ReferenceSample r = path.at(t);
    peak_accel = std::max(peak_accel, std::abs(r.v_dot - 0.0));
    if (t > 5.0 && t < profile.endTime() - 5.0) {
      ASSERT_NEAR(r.v, 0.1, 1e-6) << t;
    }
  }
  EXPECT_LE(peak_accel, 0.05 * (1 + 1e-3));
  EXPECT_GT(peak_accel, 0.05 * 0.99);  // the ramp uses its limit (15/8 of the mean)
  expectRatesMatchDifferences(path, 0.1, 3.6, "ramp up");
  expectRatesMatchDifferences(path, 4.0, profile.endTime() - 4.0, "cruise");
  expectRatesMatchDifferences(path, profile.endTime() - 3.7, profile.endTime() - 0.05, "ramp down");
}

TEST(WaypointPathTest, APathsExtentIsItsLengthAndItsTimeAsTheSpeedProfileGivesThem) {
  // Along x, 1.25 m: a ramp of 15 v / (8 A) = 3.75 s covers v T / 2 = 0.1875 m (a quintic
  // smoothstep peaks at 15/8 of its mean acceleration), so 0.875 m at 0.1 m/s between: 16.25 s.
  const WaypointPath straight(xyPoints({{0, 0}, {0.25, 0}, {0.5, 0}, {0.75, 0}, {1.0, 0}, {1.25, 0}}), false, 0.1, 0.05);
  const std::optional<PathExtent> e = straight.extent();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, PathExtent::Kind::Path);
  EXPECT_NEAR(e->length_m, 1.25, 1e-12);
  EXPECT_NEAR(e->end_s, 16.25, 1e-9);
  const WaypointPath lap(builtinRegistry().trajectory("lap", "t")->default_points, true, 0.1, 0.0);
  ASSERT_TRUE(lap.extent());
  EXPECT_EQ(lap.extent()->kind, PathExtent::Kind::Lap);
  EXPECT_EQ(lap.extent()->end_s, std::numeric_limits<double>::infinity());
  // A lap at speed ends where it began, and half of one does not.
  const double lap_s = lap.extent()->lap_s;
  EXPECT_NEAR(lap.at(lap_s).x, lap.at(0.0).x, 1e-9);
  EXPECT_NEAR(lap.at(lap_s).y, lap.at(0.0).y, 1e-9);
  EXPECT_GT(std::hypot(lap.at(0.5 * lap_s).x - lap.at(0.0).x, lap.at(0.5 * lap_s).y - lap.at(0.0).y), 0.5);
  const std::vector<PathPoint> samples = builtinRegistry().trajectory("recorded", "t")->default_points;
  const RecordedPath recorded(samples, 0.0);
  ASSERT_TRUE(recorded.extent());
  EXPECT_EQ(recorded.extent()->kind, PathExtent::Kind::Recording);
  EXPECT_EQ(recorded.extent()->end_s, samples.back().t - samples.front().t);
  EXPECT_FALSE(testing::loadPaperCase("circle-1").trajectory.make()->extent()) << "the paper's shapes never end";
}

TEST(WaypointPathTest, AShortPathPeaksBelowItsSpeedAndStillStopsWithinItsLimit) {
  const std::vector<PathPoint> p = xyPoints({{0, 0}, {0.02, 0}, {0.04, 0.005}, {0.06, 0.01}, {0.08, 0.01}, {0.1, 0.01}});
  const WaypointPath path(p, false, 1.0, 0.05);
  EXPECT_LT(path.profile().peakSpeed(), 1.0);
  EXPECT_NEAR(path.profile().peakSpeed(), std::sqrt(8 * 0.05 * path.length() / 15), 1e-12);
  const ReferenceSample end = path.at(path.profile().endTime());
  EXPECT_NEAR(end.x, 0.1, 1e-9);
  EXPECT_EQ(end.v, 0.0);
}

TEST(WaypointPathTest, ALapRepeatsItselfSmoothlyWithAContinuousHeading) {
  const std::vector<PathPoint> p = builtinRegistry().trajectory("lap", "t")->default_points;
  const WaypointPath lap(p, true, 0.1, 0.0);
  const double period = lap.length() / 0.1;
  for (double t : {0.0, 3.3, 17.0}) {
    const ReferenceSample a = lap.at(t), b = lap.at(t + 2 * period);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_NEAR(b.theta - a.theta, 2 * 2 * std::numbers::pi, 1e-9);  // one counter-clockwise turn a lap
    EXPECT_NEAR(a.omega, b.omega, 1e-8);
    EXPECT_NEAR(a.omega_dot, b.omega_dot, 1e-7);
  }
  // Through the seam (the first waypoint) every rate is continuous: differences match there too.
  expectRatesMatchDifferences(lap, period - 0.3, period + 0.3, "seam");
  expectRatesMatchDifferences(lap, 0.2, period, "lap");
  // From rest: the ramp, then the same path.
  const WaypointPath from_rest(p, true, 0.1, 0.02);
  EXPECT_EQ(from_rest.at(0.0).v, 0.0);
  EXPECT_NEAR(from_rest.at(30.0).v, 0.1, 1e-6);
  expectRatesMatchDifferences(from_rest, 0.05, 9.0, "ramp");
}

TEST(WaypointPathTest, ACircleOf36WaypointsTracksLikeThePapersCircle) {
  const Scenario analytic = testing::loadPaperCase("circle-1");
  const double cx = analytic.trajectory.get("center_x_m"), cy = analytic.trajectory.get("center_y_m");
  const double r = analytic.trajectory.get("radius_m"), period = analytic.trajectory.get("period_s");
  Scenario waypoints = analytic;
  waypoints.trajectory = TrajectorySpec::defaults(builtinRegistry().trajectory("lap", "t"));
  waypoints.trajectory.set("speed_mps", 2 * std::numbers::pi * r / period);
  waypoints.trajectory.set("accel_mps2", 0.0);
  waypoints.trajectory.points.clear();
  for (int k = 0; k < 36; ++k) {
    const double phase = 2 * std::numbers::pi * k / 36;
    waypoints.trajectory.points.push_back({0.0, cx + r * std::cos(phase), cy + r * std::sin(phase)});
  }
  const RunSummary a = testing::simulate(analytic), w = testing::simulate(waypoints);
  ASSERT_EQ(a.status, RunStatus::Ok);
  ASSERT_EQ(w.status, RunStatus::Ok);
  EXPECT_NEAR(w.metrics.mse_x, a.metrics.mse_x, 0.01 * a.metrics.mse_x);
  EXPECT_NEAR(w.metrics.mse_y, a.metrics.mse_y, 0.01 * a.metrics.mse_y);
  EXPECT_NEAR(w.metrics.mse_theta, a.metrics.mse_theta, 0.01 * a.metrics.mse_theta);
  // And the reference itself is the circle to within a fraction of a millimetre.
  const auto path = waypoints.trajectory.make();
  const Circle circle(CircleParams{cx, cy, r, period});
  for (double t = 0.0; t < period; t += 0.7) {
    const ReferenceSample c = circle.at(t), p = path->at(t);
    EXPECT_NEAR(p.x, c.x, 1e-4) << t;
    EXPECT_NEAR(p.y, c.y, 1e-4) << t;
    EXPECT_NEAR(p.theta, c.theta, 1e-3) << t;
    EXPECT_NEAR(p.omega, c.omega, 2e-3) << t;
  }
}

TEST(RecordedPathTest, FollowsItsSamplesInTimeAndStopsAtTheirEnd) {
  std::vector<PathPoint> samples;
  for (int k = 0; k <= 100; ++k) {
    const double t = 2.0 + 0.2 * k;  // time starts at the first sample
    samples.push_back({t, 0.5 * std::sin(0.1 * (t - 2.0)), 0.3 * (t - 2.0) * 0.1});
  }
  const RecordedPath exact(samples, 0.0);
  EXPECT_NEAR(exact.duration(), 20.0, 1e-12);
  for (std::size_t k = 0; k < samples.size(); k += 7) {
    const ReferenceSample r = exact.at(samples[k].t - 2.0);
    EXPECT_NEAR(r.x, samples[k].x, 1e-12);
    EXPECT_NEAR(r.y, samples[k].y, 1e-12);
  }
  expectRatesMatchDifferences(exact, 0.1, 19.9, "interpolated");
  const RecordedPath smooth(samples, 2.0);
  expectRatesMatchDifferences(smooth, 0.1, 19.9, "smoothed");
  EXPECT_EQ(smooth.at(25.0).v, 0.0);
  EXPECT_NEAR(smooth.at(25.0).x, smooth.at(20.0).x, 1e-12);
}

// The checks, each naming the key and the value.
std::string makeError(const std::string& type, std::vector<PathPoint> points, std::vector<std::pair<std::string, double>> set = {}) {
  TrajectorySpec spec = TrajectorySpec::defaults(builtinRegistry().trajectory(type, "t"));
  spec.points = std::move(points);
  for (const auto& [k, v] : set) spec.set(k, v);
  return testing::invalidArgumentMessage([&] { (void)spec.make(); });
}

TEST(UserPathTest, BadPointsAreRefusedNamingTheKeyAndTheValue) {
  EXPECT_EQ(makeError("waypoints", xyPoints({{0, 0}, {1, 0}, {2, 0}})),
            "trajectory.points: expected at least 6 waypoints, got 3");
  EXPECT_EQ(makeError("lap", xyPoints({{0, 0}, {1, 0}})), "trajectory.points: expected at least 3 waypoints, got 2");
  EXPECT_EQ(makeError("waypoints", xyPoints({{0, 0}, {1, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}})),
            "trajectory.points[2]: expected a point apart from points[1], got the same point (1, 0)");
  EXPECT_EQ(makeError("waypoints", xyPoints({{0, 0}, {1, 0}, {NAN, 0}, {2, 0}, {3, 0}, {4, 0}})),
            "trajectory.points[2].x: expected a finite number within ±1e6 m, got nan");
  EXPECT_EQ(makeError("waypoints", xyPoints({{0, 0}, {1, 0}, {2, 1e7}, {2, 0}, {3, 0}, {4, 0}})),
            "trajectory.points[2].y: expected a finite number within ±1e6 m, got 1e+07");
  std::vector<PathPoint> unsorted = builtinRegistry().trajectory("recorded", "t")->default_points;
  std::swap(unsorted[3].t, unsorted[4].t);
  EXPECT_EQ(makeError("recorded", unsorted), "trajectory.samples[4].t: expected a time after samples[3]'s 4 s, got 3");
  std::vector<PathPoint> repeated = builtinRegistry().trajectory("recorded", "t")->default_points;
  repeated[5].t = repeated[4].t;
  EXPECT_EQ(makeError("recorded", repeated), "trajectory.samples[5].t: expected a time after samples[4]'s 4 s, got 4");
  EXPECT_EQ(makeError("recorded", builtinRegistry().trajectory("recorded", "t")->default_points, {{"smoothing_s", 0.5}}),
            "trajectory.smoothing_s: expected a knot spacing the samples can fill (every knot span needs samples of its "
            "own; a longer one, or 0 to pass through every sample), got 0.5 s, with too few samples after t = 0 s");
  // Bounds that keep the fits' time and memory finite.
  EXPECT_EQ(makeError("recorded", builtinRegistry().trajectory("recorded", "t")->default_points, {{"smoothing_s", 1e-300}}),
            "trajectory.smoothing_s: expected a knot spacing the samples can fill (every knot span needs samples of its "
            "own; a longer one, or 0 to pass through every sample), got 1e-300 s, with too few samples after t = 0 s");
  std::vector<PathPoint> many;
  for (int k = 0; k <= 5000; ++k) many.push_back({0.0, 0.01 * k, 0.0});
  EXPECT_EQ(makeError("waypoints", many), "trajectory.points: expected at most 5000 waypoints, got 5001");
  // A lap that repeats its first point at its end; a ramp beyond a double; times too close.
  std::vector<PathPoint> closing = builtinRegistry().trajectory("lap", "t")->default_points;
  closing.push_back(closing.front());
  EXPECT_EQ(makeError("lap", closing),
            "trajectory.points[6]: expected a point apart from points[0] (a lap goes back to its first point by itself), "
            "got the same point (0, 0)");
  EXPECT_EQ(makeError("lap", builtinRegistry().trajectory("lap", "t")->default_points, {{"speed_mps", 1e10}, {"accel_mps2", 1e-300}})
                .rfind("trajectory.accel_mps2: expected an acceleration that reaches the speed within a double's range", 0),
            0u);
  std::vector<PathPoint> instant;
  for (int k = 0; k < 8; ++k) instant.push_back({1e-300 * k, 0.1 * k, 0.01 * k * k});
  EXPECT_EQ(makeError("recorded", instant).rfind("trajectory.samples: expected points a spline can be evaluated through", 0), 0u)
      << makeError("recorded", instant);
  // A log's Unix times are times like any other: the recording starts at its first.
  std::vector<PathPoint> epoch = builtinRegistry().trajectory("recorded", "t")->default_points;
  for (PathPoint& p : epoch) p.t += 1.7e9;
  EXPECT_EQ(makeError("recorded", epoch), "(no exception)");
  epoch.back().t = epoch.front().t + 2e6;
  EXPECT_EQ(makeError("recorded", epoch), "trajectory.samples[30].t: expected a time within 1e6 s of the first sample's, got 1.702e+09");
  // A recording that stands still has no heading there.
  std::vector<PathPoint> still;
  for (int k = 0; k < 10; ++k) still.push_back({double(k), k < 5 ? 0.0 : 0.1 * (k - 4), 0.0});
  EXPECT_EQ(makeError("recorded", still, {{"smoothing_s", 0.0}}),
            "trajectory.samples: expected a path that keeps moving (where it stops it has no heading), got a stop "
            "between samples[0] and samples[1] at t = 0.3549 s (smooth more, or cut out where the robot stands still)");
  // A path that doubles back on itself reverses at a cusp: no heading there either.
  EXPECT_EQ(makeError("waypoints", xyPoints({{0, 0}, {0.25, 0}, {0.2, 0}, {0.75, 0}, {1, 0}, {1.25, 0}})).rfind(
                "trajectory.points: expected a path that ", 0),
            0u);
  // The cause is named by the waypoints that make it, in the user's own numbering: a reversal...
  EXPECT_EQ(makeError("waypoints", xyPoints({{0, 0}, {0.5, 0}, {1, 0}, {1.5, 0}, {2, 0}, {1.5, 0.001}, {1, 0.002}, {0.5, 0.003}})),
            "trajectory.points: expected a path that turns smoothly, got a reversal at points[4] (points[3] → points[4] → "
            "points[5] turn back by 179.9°): the spline through them has a reversal or a turn on the spot at s = 1.946 m "
            "(a robot cannot turn back along a path: round the turn with waypoints around it)");
  // ... (a lap that goes back and forth along one line turns back at its first point too) ...
  EXPECT_EQ(makeError("lap", xyPoints({{0, 0}, {1, 0}, {2, 0}, {1, 0.001}})),
            "trajectory.points: expected a path that keeps moving (where it stops it has no heading), got a reversal at "
            "points[0] (points[3] → points[0] → points[1] turn back by 179.9°): the spline through them has a stop at "
            "s = 0.01594 m (a robot cannot turn back along a path: round the turn with waypoints around it)");
  // ... or two waypoints far closer than the rest, though the spline turns on the spot a waypoint
  // before them (this was "near points[0]").
  EXPECT_EQ(makeError("waypoints", xyPoints({{0, 0}, {0.25, 0}, {0.2500001, 0}, {0.75, 0}, {1, 0}, {1.25, 0}, {1.5, 0}})),
            "trajectory.points: expected a path that turns smoothly, got points[1] and points[2] 1e-07 m apart, beside "
            "waypoints 0.25 m apart: the spline through them has a reversal or a turn on the spot at s = 0.008946 m "
            "(space the waypoints more evenly, or drop one of the two)");
  // A tight turn is no reversal: a spike between two waypoints a quarter metre apart makes one.
  EXPECT_EQ(makeError("waypoints", xyPoints({{0, 0}, {0.25, 0}, {0.5, 0}, {0.6, 0.3}, {0.75, 0}, {1, 0}, {1.25, 0}})),
            "(no exception)");
  // Open paths must be able to stop.
  EXPECT_EQ(makeError("waypoints", corridor(), {{"accel_mps2", 0.0}}), "trajectory.accel_mps2: expected a number > 0, got 0");
  EXPECT_EQ(makeError("waypoints", corridor()), "(no exception)");
}

TEST(UserPathTest, APathIsFittedOnceForEveryRunOfIt) {
  const auto spec_of = [](double shift) {
    TrajectorySpec spec = TrajectorySpec::defaults(builtinRegistry().trajectory("lap", "t"));
    for (PathPoint& p : spec.points) p.x += shift;
    return spec;
  };
  const TrajectorySpec lap = spec_of(0.0);
  const std::shared_ptr<const Trajectory> first = lap.shared();
  // An equal spec (a copy, as each sampled robot's scenario holds) gets the same fit...
  EXPECT_EQ(spec_of(0.0).shared().get(), first.get());
  // ... which gives make()'s numbers, bit for bit.
  const std::unique_ptr<Trajectory> fresh = lap.make();
  for (int k = 0; k <= 600; ++k) {
    const ReferenceSample a = first->at(0.1 * k), b = fresh->at(0.1 * k);
    ASSERT_EQ(std::vector<double>({a.x, a.y, a.theta, a.v, a.omega, a.v_dot, a.omega_dot}),
              std::vector<double>({b.x, b.y, b.theta, b.v, b.omega, b.v_dot, b.omega_dot})) << 0.1 * k;
  }
  // Another path, or another value of the same path, is a fit of its own.
  EXPECT_NE(spec_of(0.5).shared().get(), first.get());
  TrajectorySpec faster = lap;
  faster.set("speed_mps", 2 * lap.get("speed_mps"));
  EXPECT_NE(faster.shared().get(), first.get());
  // The same points as an open path are another reference (a lap closes itself).
  TrajectorySpec open = TrajectorySpec::defaults(builtinRegistry().trajectory("waypoints", "t"));
  open.points = lap.points;
  EXPECT_NE(open.shared().get(), first.get());
  // Four paths are kept, the one used last first: after three others the first is still there,
  // and being used keeps it...
  EXPECT_EQ(lap.shared().get(), first.get());
  for (int k = 1; k <= 3; ++k) (void)spec_of(k).shared();
  EXPECT_EQ(lap.shared().get(), first.get());
  for (int k = 4; k <= 6; ++k) (void)spec_of(k).shared();
  EXPECT_EQ(lap.shared().get(), first.get());
  // ... and after four others it is fitted again (to the same numbers).
  for (int k = 7; k <= 10; ++k) (void)spec_of(k).shared();
  const std::shared_ptr<const Trajectory> again = lap.shared();
  EXPECT_NE(again.get(), first.get());
  EXPECT_EQ(again->at(12.3).x, first->at(12.3).x);
  // A path no spline can follow is refused each time, never kept.
  TrajectorySpec bad = TrajectorySpec::defaults(builtinRegistry().trajectory("recorded", "t"));
  bad.set("smoothing_s", 0.5);
  EXPECT_THROW((void)bad.shared(), std::invalid_argument);
  EXPECT_THROW((void)bad.shared(), std::invalid_argument);
  // The paper's shapes are built each time.
  const TrajectorySpec circle = TrajectorySpec::defaults(builtinRegistry().trajectory("circle", "t"));
  EXPECT_NE(circle.shared().get(), circle.shared().get());
}

TEST(UserPathTest, ThreadsAskingForTheSamePathAtOnceShareOneFit) {
  // Under ThreadSanitizer too (tests/tsan): the cache's look-ups and insertions from two threads.
  TrajectorySpec spec = TrajectorySpec::defaults(builtinRegistry().trajectory("waypoints", "t"));
  spec.points.back().y += 0.0123;  // a path no other test has fitted
  std::vector<std::shared_ptr<const Trajectory>> got(8);
  {
    std::vector<std::jthread> threads;
    for (std::size_t i = 0; i < got.size(); ++i) threads.emplace_back([&, i] { got[i] = spec.shared(); });
  }
  // Each thread may fit it while another does, but all get the one fit kept first.
  const std::shared_ptr<const Trajectory> kept = spec.shared();
  for (const auto& g : got) EXPECT_EQ(g.get(), kept.get());
}

}  // namespace
}  // namespace wmr
