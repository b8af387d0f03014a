#include "trajectory/user_path.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common/demand.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Below this speed along the spline's parameter (m per m or m/s) the tangent has no direction.
constexpr double kStillSpeed = 1e-4;
// Heading table points per knot span, and the largest turn allowed between two of them.
constexpr int kHeadingPerSpan = 2;
constexpr int kMaxTableDepth = 12;  // a 4096th of a table step
constexpr double kMaxTableTurn = 0.25 * std::numbers::pi;
// A lap's spline runs through this many waypoints before and after the lap (wrapped around), so
// that the ends' influence, which an interpolating quintic damps by about 0.43 per knot, is below
// 1e-14 at the lap: the closed path is C⁴ at its seam to rounding.
constexpr int kLapPadding = 40;
// Samples per waypoint interval for the arc-length fit (its |P'| is then 1 to about 1e-6), and
// the waypoint intervals sampled beyond each end of a lap.
constexpr int kResample = 16;
constexpr int kLapResamplePadding = 12;
// Bounds on a path's points, for the fits' time and memory: a drawn or planned path has tens or
// hundreds of waypoints (each becomes 16 samples of the arc-length fit); a recording of 100 000
// samples is 10 minutes at 6 ms.
constexpr std::size_t kMaxWaypoints = 5000;
constexpr std::size_t kMaxSamples = 100000;

PathSpline::Point pointOf(const PathPoint& p) { return {p.x, p.y}; }

// The quintic smoothstep h(τ) = 10τ³ − 15τ⁴ + 6τ⁵, its integral H and derivative h'.
double smoothstep(double t) { return t * t * t * (10.0 + t * (-15.0 + 6.0 * t)); }
double smoothstepIntegral(double t) { return t * t * t * t * (2.5 + t * (-3.0 + t)); }
double smoothstepRate(double t) { return 30.0 * t * t * (1.0 - t) * (1.0 - t); }

}  // namespace

SplineReference::SplineReference(PathSpline spline, double from, double to, const Where& where)
    : spline_(std::move(spline)), from_(from), to_(to) {
  WMR_DEMAND(spline_.valid() && to_ > from_);
  const std::size_t spans = spline_.distinctKnots().size();
  const std::size_t count = std::max<std::size_t>(256, spans * kHeadingPerSpan) + 1;
  const double step = (to_ - from_) / static_cast<double>(count - 1);
  const auto near = [&](double q) {
    // "near points[4] at s = 1.95 m", "between points[3] and points[4] at s = …", "near t = 3.2 s".
    const std::string value = std::string(where.parameter) + " = " + formatSignificant(q - where.origin) + " " + where.unit;
    std::string text = "near " + value;
    const std::vector<double>& marks = where.marks;
    if (!marks.empty()) {
      // The last mark at or before the place, and the next one (a lap's last is followed by its
      // first, one lap further); within a quarter of the way of one of them, that one alone.
      const double at = q - where.origin;
      const auto after = std::upper_bound(marks.begin(), marks.end(), at);
      const std::size_t i = after == marks.begin() ? 0 : static_cast<std::size_t>(after - marks.begin()) - 1;
      // A lap's last interval ends where the path does, at its first point again; an open path's
      // last mark has no interval after it (fraction 0: near it).
      const bool last = i + 1 == marks.size();
      const std::size_t j = last ? 0 : i + 1;
      const double end = !last ? marks[j] : where.closed ? to_ - where.origin : marks[i];
      const double fraction = end > marks[i] ? (at - marks[i]) / (end - marks[i]) : 0.0;
      const std::string key = where.mark_key;
      const auto name = [&](std::size_t k) { return key + "[" + std::to_string(k) + "]"; };
      if (fraction <= 0.25)
        text = "near " + name(i) + " at " + value;
      else if (fraction >= 0.75)
        text = "near " + name(j) + " at " + value;
      else
        text = "between " + name(i) + " and " + name(j) + " at " + value;
    }
    return text + " (" + where.hint + ")";
  };
  // The user's points' reason when they show one ("points[1] and points[2] 1e-07 m apart …"):
  // the spline can fail some knots away from it, where its ringing turns it first.
  const auto got = [&](const std::string& what, double q) {
    if (where.cause) {
      const Where::Cause cause = where.cause(q - where.origin);
      if (!cause.reason.empty())
        return cause.reason + ": the spline through them has " + what + " at " + where.parameter + " = " +
               formatSignificant(q - where.origin) + " " + where.unit + " (" + cause.hint + ")";
    }
    return what + " " + near(q);
  };
  const auto heading = [&](double q) {
    const PathSpline::Derivatives all = spline_.at(q);
    if (!all.p.allFinite() || !all.d1.allFinite() || !all.d2.allFinite() || !all.d3.allFinite())
      throwInvalid(where.field, "points a spline can be evaluated through (some are too close together)",
                   got("a curve beyond a double", q));
    const PathSpline::Point d = all.d1;
    if (!(d.norm() >= kStillSpeed))
      throwInvalid(where.field, "a path that keeps moving (where it stops it has no heading)", got("a stop", q));
    return std::atan2(d.y(), d.x());
  };
  // The table: evenly spaced, and halved where the heading turns by more than kMaxTableTurn
  // between two entries (a tight turn), down to kMaxTableDepth halvings; a turn still that sharp
  // there is a reversal (a cusp), where the heading flips.
  const std::function<void(double, double, double, int)> refine = [&](double qa, double qb, double wb, int depth) {
    const double unwrapped = wb + kTwoPi * std::round((heading_.back() - wb) / kTwoPi);
    if (std::abs(unwrapped - heading_.back()) <= kMaxTableTurn) {
      at_.push_back(qb);
      heading_.push_back(unwrapped);
      return;
    }
    if (depth == kMaxTableDepth)
      throwInvalid(where.field, "a path that turns smoothly", got("a reversal or a turn on the spot", qb));
    const double mid = 0.5 * (qa + qb);
    refine(qa, mid, heading(mid), depth + 1);
    refine(mid, qb, wb, depth + 1);
  };
  at_.reserve(count);
  heading_.reserve(count);
  at_.push_back(from_);
  heading_.push_back(heading(from_));
  for (std::size_t k = 1; k < count; ++k) {
    const double q = k + 1 == count ? to_ : from_ + step * static_cast<double>(k);
    refine(at_.back(), q, heading(q), 0);
  }
}

double SplineReference::headingNear(double q, double wrapped) const {
  // The table entry nearest q (the entries increase).
  auto it = std::lower_bound(at_.begin(), at_.end(), q);
  if (it == at_.end() || (it != at_.begin() && q - *(it - 1) < *it - q)) --it;
  const double reference = heading_[static_cast<std::size_t>(it - at_.begin())];
  return wrapped + kTwoPi * std::round((reference - wrapped) / kTwoPi);
}

ReferenceSample SplineReference::at(double q, double q_dot, double q_ddot) const {
  q = std::clamp(q, from_, to_);
  const PathSpline::Derivatives d = spline_.at(q);
  const double g2 = d.d1.squaredNorm(), g = std::sqrt(g2);
  const double cross = d.d1.x() * d.d2.y() - d.d1.y() * d.d2.x();       // P' × P''
  const double cross3 = d.d1.x() * d.d3.y() - d.d1.y() * d.d3.x();      // P' × P''' = (P' × P'')'
  const double dot = d.d1.dot(d.d2);                                    // P'·P'' = |P'| |P'|'
  const double turn = cross / g2;                                       // dθ/dq
  ReferenceSample s;
  s.x = d.p.x();
  s.y = d.p.y();
  s.theta = headingNear(q, std::atan2(d.d1.y(), d.d1.x()));
  s.v = g * q_dot;                                                      // eq. (19)
  s.omega = turn * q_dot;                                               // eq. (20)
  s.v_dot = dot / g * q_dot * q_dot + g * q_ddot;
  s.omega_dot = (cross3 / g2 - 2.0 * cross * dot / (g2 * g2)) * q_dot * q_dot + turn * q_ddot;
  return s;
}

SpeedProfile::SpeedProfile(double length, double speed, double accel, bool closed)
    : length_(length), peak_(speed), closed_(closed) {
  WMR_DEMAND(length > 0.0 && speed > 0.0 && accel >= 0.0 && (closed || accel > 0.0));
  constexpr double kNever = std::numeric_limits<double>::infinity();
  if (accel == 0.0) {
    ramp_ = 0.0;
    cruise_end_ = end_ = kNever;
    return;
  }
  // A ramp of T = 15V/(8A) covers V T/2: the smoothstep's peak rate is 15/8.
  ramp_ = 15.0 * speed / (8.0 * accel);
  if (!closed && speed * ramp_ > length) {  // two ramps would overshoot: peak at √(8AL/15)
    peak_ = std::sqrt(8.0 * accel * length / 15.0);
    ramp_ = 15.0 * peak_ / (8.0 * accel);
  }
  cruise_end_ = closed ? kNever : ramp_ + (length - peak_ * ramp_) / peak_;
  end_ = closed ? kNever : cruise_end_ + ramp_;
}

SpeedProfile::State SpeedProfile::at(double t) const {
  t = std::max(t, 0.0);
  if (ramp_ == 0.0) return {peak_ * t, peak_, 0.0};
  if (t < ramp_) {
    const double tau = t / ramp_;
    return {peak_ * ramp_ * smoothstepIntegral(tau), peak_ * smoothstep(tau), peak_ * smoothstepRate(tau) / ramp_};
  }
  if (t < cruise_end_) return {0.5 * peak_ * ramp_ + peak_ * (t - ramp_), peak_, 0.0};
  if (t < end_) {
    const double tau = (end_ - t) / ramp_;
    return {length_ - peak_ * ramp_ * smoothstepIntegral(tau), peak_ * smoothstep(tau),
            -peak_ * smoothstepRate(tau) / ramp_};
  }
  return {length_, 0.0, 0.0};
}

namespace {

/// The waypoints (a lap: wrapped kLapPadding deep on each side, its first point again at the
/// lap's end) with chord-length parameters; first and last index of the path itself.
struct Chords {
  std::vector<double> u;
  std::vector<PathSpline::Point> points;
  std::size_t first = 0, last = 0;
};

Chords chords(std::span<const PathPoint> waypoints, bool closed) {
  Chords c;
  const auto n = static_cast<long>(waypoints.size());
  const long lo = closed ? -kLapPadding : 0, hi = closed ? n + kLapPadding : n - 1;
  for (long i = lo; i <= hi; ++i) {
    const PathSpline::Point q = pointOf(waypoints[static_cast<std::size_t>(((i % n) + n) % n)]);
    c.u.push_back(c.points.empty() ? 0.0 : c.u.back() + (q - c.points.back()).norm());
    c.points.push_back(q);
  }
  c.first = static_cast<std::size_t>(-lo);
  c.last = c.first + static_cast<std::size_t>(closed ? n : n - 1);
  return c;
}

/// What in the waypoints makes a spline through them fail: a reversal (the path turns back at a
/// waypoint) or two waypoints far closer than those beside them. A failure of the spline is named
/// by the one nearest it in waypoints (an interpolating spline rings some knots away from its
/// cause), the sharper of two equally near.
class WaypointCauses {
 public:
  WaypointCauses(std::span<const PathPoint> points, bool closed) : closed_(closed), n_(points.size()) {
    const auto at = [&](std::size_t i) { return pointOf(points[i % n_]); };
    const std::size_t chords = closed ? n_ : n_ - 1;
    std::vector<double> length(chords);
    for (std::size_t i = 0; i < chords; ++i) length[i] = (at(i + 1) - at(i)).norm();
    for (std::size_t i = 0; i < n_; ++i) {
      // The turn at waypoint i, between the chords into it and out of it.
      if (closed || (i > 0 && i + 1 < n_)) {
        const PathSpline::Point in = at(i) - at(i + n_ - 1), out = at(i + 1) - at(i);
        const double turn = std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
        if (turn > kReversalTurn) {
          const auto name = [&](std::size_t k) { return "points[" + std::to_string(k % n_) + "]"; };
          found_.push_back({static_cast<double>(i), turn / std::numbers::pi,
                            "a reversal at " + name(i) + " (" + name(i + n_ - 1) + " → " + name(i) + " → " + name(i + 1) +
                                " turn back by " + formatSignificant(turn * 180.0 / std::numbers::pi) + "°)",
                            "a robot cannot turn back along a path: round the turn with waypoints around it"});
        }
      }
      // Chord i, against the shorter of the chords beside it.
      if (i < chords) {
        double beside = std::numeric_limits<double>::infinity();
        if (closed || i > 0) beside = std::min(beside, length[(i + chords - 1) % chords]);
        if (closed || i + 1 < chords) beside = std::min(beside, length[(i + 1) % chords]);
        const double ratio = length[i] / beside;
        if (ratio < kCloseRatio)
          found_.push_back({static_cast<double>(i) + 0.5, 1.0 - ratio,
                            "points[" + std::to_string(i) + "] and points[" + std::to_string((i + 1) % n_) + "] " +
                                formatSignificant(length[i]) + " m apart, beside waypoints " + formatSignificant(beside) +
                                " m apart",
                            "space the waypoints more evenly, or drop one of the two"});
      }
    }
  }
  /// The cause nearest waypoint `index` (fractional: between two), or an empty one.
  SplineReference::Where::Cause nearest(double index) const {
    // The nearest, then the sharpest of those within half a waypoint of it.
    const auto distance_of = [&](const Found& f) {
      const double d = std::abs(f.index - index);
      return closed_ ? std::min(d, static_cast<double>(n_) - d) : d;
    };
    double least = std::numeric_limits<double>::infinity();
    for (const Found& f : found_) least = std::min(least, distance_of(f));
    const Found* best = nullptr;
    for (const Found& f : found_)
      if (distance_of(f) <= least + 0.5 && (!best || f.severity > best->severity)) best = &f;
    return best ? SplineReference::Where::Cause{best->reason, best->hint} : SplineReference::Where::Cause{};
  }
  /// The closest pair alone (a spline system that cannot be solved), or an empty one.
  SplineReference::Where::Cause closestPair() const {
    const Found* best = nullptr;
    for (const Found& f : found_)
      if (f.index != std::floor(f.index) && (!best || f.severity > best->severity)) best = &f;
    return best ? SplineReference::Where::Cause{best->reason, best->hint} : SplineReference::Where::Cause{};
  }

 private:
  // A turn of more than 120° at a waypoint is a turn back; a chord a hundredth of the shorter
  // one beside it, a pair far closer than the rest.
  static constexpr double kReversalTurn = 2.0 * std::numbers::pi / 3.0;
  static constexpr double kCloseRatio = 0.01;
  struct Found {
    double index;     // the waypoint (a pair: halfway between its two)
    double severity;  // in [0, 1]
    std::string reason, hint;
  };
  bool closed_;
  std::size_t n_;
  std::vector<Found> found_;
};

}  // namespace

WaypointPath::WaypointPath(std::span<const PathPoint> points, bool closed, double speed, double accel)
    : closed_(closed), profile_(1.0, 1.0, 1.0, true) {
  try {
    build(points, speed, accel);
  } catch (const SplineFitError&) {
    const SplineReference::Where::Cause pair = WaypointCauses(points, closed).closestPair();
    throwInvalid("trajectory.points", "waypoints a spline can be fitted through (some are too close together)",
                 pair.reason.empty() ? "a system that cannot be solved"
                                     : pair.reason + ": a system that cannot be solved (" + pair.hint + ")");
  }
}

void WaypointPath::build(std::span<const PathPoint> points, double speed, double accel) {
  const bool closed = closed_;
  WMR_DEMAND(points.size() >= (closed ? 3u : 6u));
  // 1. A quintic through the waypoints over their chord lengths; an open path leaves its ends
  //    along its first and last chord (free ends would let the spline swing out of a straight
  //    start).
  const Chords c = chords(points, closed);
  const std::size_t n = c.points.size();
  const auto chordTangent = [&](std::size_t a, std::size_t b) -> PathSpline::Point {
    return (c.points[b] - c.points[a]).normalized();
  };
  const PathSpline by_chord = closed ? PathSpline::interpolate(c.u, c.points)
                                     : PathSpline::interpolate(c.u, c.points, chordTangent(0, 1), chordTangent(n - 2, n - 1));
  // 2. The same curve sampled kResample times per interval, each sample at its arc length (four-
  //    point Gauss-Legendre on each piece between samples), and fitted again over that arc
  //    length (a lap: only near its own intervals), so that the path's parameter is its length
  //    and a constant s-dot is a constant speed.
  const std::size_t j0 = closed ? c.first - kLapResamplePadding : 0;
  const std::size_t j1 = closed ? c.last + kLapResamplePadding : n - 1;
  std::vector<double> s{0.0};
  std::vector<PathSpline::Point> resampled{c.points[j0]};
  std::vector<double> knot_s(n, 0.0);  // arc length at each chord point, from point j0
  for (std::size_t j = j0; j < j1; ++j) {
    double u = c.u[j];
    for (int m = 1; m <= kResample; ++m) {
      const double next = m == kResample ? c.u[j + 1] : c.u[j] + (c.u[j + 1] - c.u[j]) * m / kResample;
      s.push_back(s.back() + by_chord.arcLengthPiece(u, next));
      resampled.push_back(m == kResample ? c.points[j + 1] : by_chord.point(next));
      u = next;
    }
    knot_s[j + 1] = s.back();
  }
  const PathSpline::Point start = by_chord.at(c.u[j0]).d1.normalized(), end = by_chord.at(c.u[j1]).d1.normalized();
  PathSpline by_length = closed ? PathSpline::interpolate(s, resampled) : PathSpline::interpolate(s, resampled, start, end);
  const double from = knot_s[c.first], to = knot_s[c.last];
  length_ = to - from;
  for (std::size_t j = c.first; j < c.first + points.size(); ++j) waypoint_s_.push_back(knot_s[j] - from);
  // A failure's place, in waypoints: the index of the last one at or before it, plus the way to
  // the next (a lap's last interval ends at its length).
  const auto index_at = [this, closed](double at) {
    const auto after = std::upper_bound(waypoint_s_.begin(), waypoint_s_.end(), at);
    const std::size_t i = after == waypoint_s_.begin() ? 0 : static_cast<std::size_t>(after - waypoint_s_.begin()) - 1;
    const double next = i + 1 < waypoint_s_.size() ? waypoint_s_[i + 1] : closed ? length_ : waypoint_s_[i];
    return static_cast<double>(i) +
           (next > waypoint_s_[i] ? std::clamp((at - waypoint_s_[i]) / (next - waypoint_s_[i]), 0.0, 1.0) : 0.0);
  };
  auto causes = std::make_shared<const WaypointCauses>(points, closed);
  SplineReference::Where where{"trajectory.points", "s", "m", from, "move the waypoints there apart or in line",
                               waypoint_s_, "points", closed};
  where.cause = [causes, index_at](double at) { return causes->nearest(index_at(at)); };
  reference_ = std::make_unique<SplineReference>(std::move(by_length), from, to, where);
  profile_ = SpeedProfile(length_, speed, accel, closed);
  // A ramp too long for a double (a huge speed, a tiny acceleration) would make the path NaN.
  const SpeedProfile::State probe = profile_.at(1.0);
  if (!std::isfinite(probe.s) || !std::isfinite(probe.s_dot) || !std::isfinite(probe.s_ddot) ||
      !std::isfinite(profile_.peakSpeed() * 15.0 / (8.0 * std::max(accel, 1e-300))))
    throwInvalid("trajectory.accel_mps2", "an acceleration that reaches the speed within a double's range",
                 formatNumber(accel) + " m/s² for " + formatNumber(speed) + " m/s");
}

std::optional<PathExtent> WaypointPath::extent() const {
  if (closed_) return PathExtent{PathExtent::Kind::Lap, length_, profile_.endTime(), length_ / profile_.peakSpeed()};
  return PathExtent{PathExtent::Kind::Path, length_, profile_.endTime(), 0.0};
}

ReferenceSample WaypointPath::at(double t) const {
  const SpeedProfile::State state = profile_.at(t);
  if (!closed_) return reference_->at(reference_->from() + state.s, state.s_dot, state.s_ddot);
  const double laps = std::floor(state.s / length_);
  ReferenceSample r = reference_->at(reference_->from() + (state.s - laps * length_), state.s_dot, state.s_ddot);
  r.theta += laps * kTwoPi * std::round(reference_->turning() / kTwoPi);
  return r;
}

RecordedPath::RecordedPath(std::span<const PathPoint> samples, double smoothing) {
  WMR_DEMAND(samples.size() >= 6 && smoothing >= 0.0);
  start_ = samples.front().t;
  duration_ = samples.back().t - start_;
  std::vector<double> t, times;  // from the first sample, and as recorded (the marks messages name)
  std::vector<PathSpline::Point> points;
  for (const PathPoint& p : samples) {
    t.push_back(p.t - start_);
    times.push_back(p.t);
    points.push_back(pointOf(p));
  }
  PathSpline spline;
  double gap = -1.0;
  try {
    spline = smoothing == 0.0 ? PathSpline::interpolate(t, points) : PathSpline::leastSquares(t, points, smoothing, &gap);
  } catch (const SplineFitError&) {
    throwInvalid("trajectory.samples", "samples a spline can be fitted through (some are too close together in time)",
                 "a system that cannot be solved");
  }
  if (smoothing > 0.0) {
    if (!spline.valid())
      throwInvalid("trajectory.smoothing_s",
                   "a knot spacing the samples can fill (every knot span needs samples of its own; a longer one, "
                   "or 0 to pass through every sample)",
                   formatNumber(smoothing) + " s, with too few samples after t = " + formatSignificant(start_ + gap) + " s");
  }
  reference_ = std::make_unique<SplineReference>(
      std::move(spline), 0.0, duration_,
      SplineReference::Where{"trajectory.samples", "t", "s", -start_,
                             "smooth more, or cut out where the robot stands still", std::move(times), "samples"});
}

ReferenceSample RecordedPath::at(double t) const {
  if (t > duration_) return reference_->at(duration_, 0.0, 0.0);  // after the recording's end: at rest
  return reference_->at(std::max(t, 0.0), 1.0, 0.0);
}

namespace {

std::vector<PathPoint> xy(std::initializer_list<std::pair<double, double>> points) {
  std::vector<PathPoint> out;
  for (const auto& [x, y] : points) out.push_back({0.0, x, y});
  return out;
}

/// A new recorded path: an arc sampled every second for 30 s.
std::vector<PathPoint> defaultSamples() {
  std::vector<PathPoint> out;
  for (int k = 0; k <= 30; ++k) {
    const double t = k, phase = 0.1 * t / 1.5;
    out.push_back({t, 1.5 * std::sin(phase), 1.5 * (1.0 - std::cos(phase))});
  }
  return out;
}

}  // namespace

TrajectoryType waypointsType() {
  TrajectoryType type{
      "waypoints",
      "your open path: a quintic spline through the waypoints, at constant speed along it, from rest to rest "
      "with limited acceleration",
      {{"speed_mps", "speed", "m/s", 0.1, ValueRule::Positive},
       {"accel_mps2", "acceleration limit", "m/s²", 0.05, ValueRule::Positive}},
      [](std::span<const double> v, std::span<const PathPoint> p) {
        return std::make_unique<WaypointPath>(p, false, v[0], v[1]);
      }};
  type.points = PathPoints::Waypoints;
  type.min_points = 6;
  type.max_points = kMaxWaypoints;
  // A corridor with two turns: along x, up, along x again, a waypoint every quarter metre (an
  // interpolating spline swings out between uneven ones: 1 cm with the waypoints half a metre
  // apart on the straights, 2.5 mm here).
  type.default_points = xy({{0.0, 0.0}, {0.25, 0.0}, {0.5, 0.0}, {0.75, 0.0}, {1.0, 0.0}, {1.3, 0.1}, {1.45, 0.35},
                            {1.5, 0.6}, {1.5, 0.9}, {1.55, 1.15}, {1.7, 1.4}, {2.0, 1.5}, {2.25, 1.5}, {2.5, 1.5},
                            {2.75, 1.5}, {3.0, 1.5}});
  return type;
}

TrajectoryType lapType() {
  TrajectoryType type{
      "lap",
      "your closed path: a quintic spline through the waypoints and back to the first, lap after lap at constant "
      "speed (acceleration limit 0: at speed from the start)",
      {{"speed_mps", "speed", "m/s", 0.1, ValueRule::Positive},
       {"accel_mps2", "acceleration limit", "m/s²", 0.0, ValueRule::NonNegative}},
      [](std::span<const double> v, std::span<const PathPoint> p) {
        return std::make_unique<WaypointPath>(p, true, v[0], v[1]);
      }};
  type.points = PathPoints::Waypoints;
  type.min_points = 3;
  type.max_points = kMaxWaypoints;
  type.closed = true;
  type.default_points = xy({{0.0, 0.0}, {1.0, 0.0}, {1.6, 0.5}, {1.0, 1.0}, {0.0, 1.0}, {-0.6, 0.5}});
  return type;
}

TrajectoryType recordedType() {
  TrajectoryType type{
      "recorded",
      "a recorded run: samples (t, x, y) from a CSV file or the scenario, through a quintic spline in time "
      "(smoothing 0: through every sample; > 0: least squares with knots that far apart)",
      {{"smoothing_s", "smoothing (knot spacing)", "s", 0.0, ValueRule::NonNegative}},
      [](std::span<const double> v, std::span<const PathPoint> p) { return std::make_unique<RecordedPath>(p, v[0]); }};
  type.points = PathPoints::Samples;
  type.min_points = 6;
  type.max_points = kMaxSamples;
  type.default_points = defaultSamples();
  return type;
}

}  // namespace wmr
