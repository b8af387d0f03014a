#pragma once
// A reference trajectory type as the registry (scenario/registry.hpp) knows it, described once:
// its name in files, its description, the fields of its parameters (key, label, unit, default and
// the rule a valid value obeys) and its factory. The field table drives the scenario file's
// reading and writing, validation ("trajectory.<key>: …") and the window's reference form.
// Each shape's source file defines its entry; a new shape is that file plus one registration line.
// A type may also take a list of points (a user's path: waypoints or recorded samples), which the
// scenario file holds under the type's points key.

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/value_check.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// The bound on a user path's coordinates (m) and on a recording's length (s): waypoints,
/// samples and recorded CSVs beyond ±1e6 are refused. Far beyond any lab (a million metres or
/// seconds), near enough that squares and sums stay exact enough for the spline's solve.
inline constexpr double kMaxPathCoordinate = 1e6;

/// A trajectory type's number ("radius_m", "radius", "m", its default, its rule).
using TrajectoryField = NumberField;

/// One point of a user's path: a waypoint (x, y; t unused) or a recorded sample (t, x, y).
struct PathPoint {
  double t = 0.0;  ///< [s], recorded samples only
  double x = 0.0;  ///< [m]
  double y = 0.0;  ///< [m]
  bool operator==(const PathPoint&) const = default;
};

/// Whether a type takes points, and which: the scenario file's key and what each point holds.
enum class PathPoints {
  None,       ///< the paper's shapes: numbers only
  Waypoints,  ///< "points": [[x, y], …]
  Samples,    ///< "samples": [[t, x, y], …] (or a CSV "file"; times strictly increasing)
};

struct TrajectoryType {
  using Factory = std::function<std::unique_ptr<Trajectory>(std::span<const double>, std::span<const PathPoint>)>;
  TrajectoryType() = default;
  TrajectoryType(std::string name_, std::string description_, std::vector<TrajectoryField> fields_, Factory make_,
                 PathPoints points_ = PathPoints::None, std::size_t min_points_ = 0, std::size_t max_points_ = 0,
                 std::vector<PathPoint> default_points_ = {})
      : name(std::move(name_)), description(std::move(description_)), fields(std::move(fields_)), make(std::move(make_)),
        points(points_), min_points(min_points_), max_points(max_points_), default_points(std::move(default_points_)) {}

  std::string name;         ///< "circle": the scenario file's trajectory.type
  std::string description;  ///< one line, naming the paper's section and equations
  std::vector<TrajectoryField> fields;
  /// Builds the reference from values in `fields` order, already checked by their rules, and the
  /// points (empty for PathPoints::None), already checked by TrajectorySpec::validate(). May throw
  /// std::invalid_argument naming "trajectory.<key>" for a path it cannot make smooth.
  Factory make;
  PathPoints points = PathPoints::None;
  std::size_t min_points = 0;               ///< fewest points a valid path has
  std::size_t max_points = 0;               ///< most points a valid path has
  bool closed = false;                      ///< a lap: its last point is followed by its first
  std::vector<PathPoint> default_points;    ///< a new path of this type

  std::optional<std::size_t> fieldIndex(std::string_view key) const;
};

/// A trajectory as a scenario holds it: its type and the values of the type's fields.
struct TrajectorySpec {
  std::shared_ptr<const TrajectoryType> type;
  std::vector<double> values;  ///< in type->fields order
  std::vector<PathPoint> points;  ///< a user's path (type->points), else empty

  /// The type's defaults.
  static TrajectorySpec defaults(std::shared_ptr<const TrajectoryType> type);
  double get(std::string_view key) const;  ///< WMR_DEMAND that the key exists
  void set(std::string_view key, double value);
  const std::string& typeName() const { return type->name; }
  /// The scenario file's key of the points: "points", "samples" (or "" for none).
  const char* pointsKey() const;
  /// Each value by its field's rule, and the points (count, finite, no repeats, increasing
  /// times); throws std::invalid_argument naming "trajectory.<key>" or "trajectory.points[i]".
  void validate() const;
  std::unique_ptr<Trajectory> make() const;  ///< validates first
  /// The same reference, shared. A user's path (type->points) is fitted once for the last few
  /// specs asked for: a process-wide cache, safe from any thread, so that the runs of one path (a
  /// scenario's read check and its run, a Monte Carlo's robots, a tuning's, the window's slider
  /// moves) fit it once. The paper's shapes are built each call (they cost nothing to build).
  std::shared_ptr<const Trajectory> shared() const;
  bool operator==(const TrajectorySpec& other) const {
    return type->name == other.type->name && values == other.values && points == other.points;
  }
};

}  // namespace wmr
