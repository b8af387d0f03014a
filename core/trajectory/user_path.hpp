#pragma once
// A user's own path as a reference (docs/model.md §13):
//   - "waypoints": an open path through points (x, y), travelled at a constant speed along its
//     arc length, starting and ending at rest with limited acceleration;
//   - "lap": a closed path through points, lap after lap, from rest or at speed from t = 0;
//   - "recorded": samples (t, x, y) of a logged run, interpolated or smoothed in time.
// Each is a quintic B-spline (PathSpline), so x_r, y_r and their derivatives up to the third are
// continuous and v_r, ω_r, v̇_r, ω̇_r are analytic on it; θ_r follows the path's tangent.

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "trajectory/path_spline.hpp"
#include "trajectory/trajectory.hpp"
#include "trajectory/trajectory_type.hpp"

namespace wmr {

/// The reference's pose and rates at a point of a spline, given the parameter's first two time
/// derivatives: with P', P'' and P''' the spline's derivatives in its parameter q,
///   v = |P'| q̇,  θ = atan2(P'_y, P'_x),  ω = (P' × P'')/|P'|² q̇,
///   v̇ = (P'·P'')/|P'| q̇² + |P'| q̈,
///   ω̇ = [(P' × P''')/|P'|² − 2 (P' × P'')(P'·P'')/|P'|⁴] q̇² + (P' × P'')/|P'|² q̈,
/// eq. (19-20) written for a parametrised curve (the heading is defined at rest too). θ is kept
/// continuous through a table of the unwrapped heading along the spline.
class SplineReference {
 public:
  /// How a message names a place on the path: "trajectory.points", "s", "m", the parameter's
  /// value that reads 0, and what the user can do about it.
  struct Where {
    const char* field;
    const char* parameter;
    const char* unit;
    double origin;
    const char* hint;
    /// The user's points along the parameter (from origin, increasing), so that a message names
    /// the two a place lies between ("between points[3] and points[4]"); empty: none named.
    std::vector<double> marks = {};
    const char* mark_key = "";  ///< "points", "samples"
    bool closed = false;        ///< a lap: after the last mark comes the first again
    /// The user's points' own reason for a failure at a place (from origin) and what to do
    /// about it: {"a reversal at points[3] (…)", "round the turn …"}; an empty reason when they
    /// show none (the place alone is named then).
    struct Cause {
      std::string reason, hint;
    };
    std::function<Cause(double)> cause = {};
  };
  /// Throws std::invalid_argument naming the field and the place where the spline's tangent
  /// vanishes (a stop: no heading) or turns by more than an eighth of a turn within 1/4096 of a
  /// table step (a reversal, a cusp).
  SplineReference(PathSpline spline, double from, double to, const Where& where);
  ReferenceSample at(double q, double q_dot, double q_ddot) const;
  const PathSpline& spline() const { return spline_; }
  double from() const { return from_; }
  double to() const { return to_; }
  /// θ(to) − θ(from), unwrapped.
  double turning() const { return heading_.back() - heading_.front(); }

 private:
  double headingNear(double q, double wrapped) const;
  PathSpline spline_;
  double from_, to_;
  std::vector<double> at_, heading_;  // the unwrapped θ at increasing q
};

/// Constant speed along the arc length with smooth ramps: from rest, s̈ follows the quintic
/// smoothstep's derivative, so s is C³ and the acceleration never exceeds `accel` (the peak of
/// the ramp is 15/8 of its mean). An open path ramps down to rest at its end and stays there; a
/// path too short to reach `speed` peaks lower.
class SpeedProfile {
 public:
  /// accel = 0: at `speed` from t = 0 (closed paths only).
  SpeedProfile(double length, double speed, double accel, bool closed);
  struct State {
    double s, s_dot, s_ddot;
  };
  State at(double t) const;
  double peakSpeed() const { return peak_; }
  double endTime() const { return end_; }  ///< an open path's stop (infinite for a lap)

 private:
  double length_, peak_, ramp_, cruise_end_, end_;
  bool closed_;
};

class WaypointPath final : public Trajectory {
 public:
  /// At least 6 points (open) or 3 (closed), validated by TrajectorySpec; speed > 0, accel >= 0
  /// (> 0 for an open path).
  WaypointPath(std::span<const PathPoint> points, bool closed, double speed, double accel);
  std::string type() const override { return closed_ ? "lap" : "waypoints"; }
  ReferenceSample at(double t) const override;
  std::optional<PathExtent> extent() const override;
  double length() const { return length_; }  ///< m: the path, or one lap
  const SpeedProfile& profile() const { return profile_; }
  /// The arc length of each waypoint along the path (the first at 0).
  const std::vector<double>& waypointArcLengths() const { return waypoint_s_; }

 private:
  void build(std::span<const PathPoint> points, double speed, double accel);
  bool closed_;
  double length_ = 0.0;
  std::unique_ptr<SplineReference> reference_;
  SpeedProfile profile_;
  std::vector<double> waypoint_s_;
};

class RecordedPath final : public Trajectory {
 public:
  /// Samples validated by TrajectorySpec (times increasing); smoothing 0 interpolates every
  /// sample, > 0 fits a least-squares spline with knots every `smoothing` seconds. Time starts at
  /// the first sample; after the last one the reference stays at its end, at rest.
  RecordedPath(std::span<const PathPoint> samples, double smoothing);
  std::string type() const override { return "recorded"; }
  ReferenceSample at(double t) const override;
  std::optional<PathExtent> extent() const override {
    return PathExtent{PathExtent::Kind::Recording, 0.0, duration_, 0.0};
  }
  double duration() const { return duration_; }

 private:
  double start_, duration_;
  std::unique_ptr<SplineReference> reference_;
};

/// Their registry entries (registered in Registry::builtin()).
TrajectoryType waypointsType();
TrajectoryType lapType();
TrajectoryType recordedType();

}  // namespace wmr
