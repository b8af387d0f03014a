#include "trajectory/trajectory_type.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <iterator>
#include <mutex>
#include <string>

#include "common/demand.hpp"

namespace wmr {

std::optional<std::size_t> TrajectoryType::fieldIndex(std::string_view key) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].key == key) return i;
  return std::nullopt;
}

TrajectorySpec TrajectorySpec::defaults(std::shared_ptr<const TrajectoryType> type) {
  WMR_DEMAND(type != nullptr);
  TrajectorySpec spec{std::move(type), {}, {}};
  for (const TrajectoryField& f : spec.type->fields) spec.values.push_back(f.default_value);
  spec.points = spec.type->default_points;
  return spec;
}

double TrajectorySpec::get(std::string_view key) const {
  const auto i = type->fieldIndex(key);
  WMR_DEMAND(i.has_value());
  return values[*i];
}

void TrajectorySpec::set(std::string_view key, double value) {
  const auto i = type->fieldIndex(key);
  WMR_DEMAND(i.has_value());
  values[*i] = value;
}

const char* TrajectorySpec::pointsKey() const {
  switch (type->points) {
    case PathPoints::Waypoints: return "points";
    case PathPoints::Samples: return "samples";
    case PathPoints::None: break;
  }
  return "";
}

namespace {
// Two waypoints closer than this are one point twice (the spline would need a corner there).
constexpr double kSamePoint = 1e-9;

void requireCoordinate(const std::string& field, double value, const char* unit) {
  if (!std::isfinite(value) || std::abs(value) > kMaxPathCoordinate)
    throwInvalid(field, std::string("a finite number within ±1e6 ") + unit, formatNumber(value));
}
}  // namespace

void TrajectorySpec::validate() const {
  WMR_DEMAND(type != nullptr && values.size() == type->fields.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    requireRule("trajectory." + type->fields[i].key, type->fields[i].rule, values[i]);
  if (type->points == PathPoints::None) {
    WMR_DEMAND(points.empty());
    return;
  }
  const std::string key = std::string("trajectory.") + pointsKey();
  const bool samples = type->points == PathPoints::Samples;
  const char* what = samples ? " samples" : " waypoints";
  if (points.size() < type->min_points)
    throwInvalid(key, "at least " + std::to_string(type->min_points) + what, std::to_string(points.size()));
  if (points.size() > type->max_points)
    throwInvalid(key, "at most " + std::to_string(type->max_points) + what, std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string at = key + "[" + std::to_string(i) + "]";
    // Times: any finite number (a log's Unix times too: time starts at the first sample), the
    // recording's length within the bound.
    if (samples) {
      requireFinite(at + ".t", points[i].t);
      if (points[i].t - points.front().t > kMaxPathCoordinate)
        throwInvalid(at + ".t", "a time within 1e6 s of the first sample's", formatNumber(points[i].t));
    }
    requireCoordinate(at + ".x", points[i].x, "m");
    requireCoordinate(at + ".y", points[i].y, "m");
    if (i == 0) continue;
    const std::string before = std::string(pointsKey()) + "[" + std::to_string(i - 1) + "]";
    if (samples) {
      if (!(points[i].t > points[i - 1].t))
        throwInvalid(at + ".t", "a time after " + before + "'s " + formatNumber(points[i - 1].t) + " s",
                     formatNumber(points[i].t));
    } else if (std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y) < kSamePoint) {
      throwInvalid(at, "a point apart from " + before,
                   "the same point (" + formatNumber(points[i].x) + ", " + formatNumber(points[i].y) + ")");
    }
  }
  // A lap closes itself: its last point repeating its first is a zero-length last leg.
  if (type->closed && points.size() > 1 &&
      std::hypot(points.back().x - points.front().x, points.back().y - points.front().y) < kSamePoint)
    throwInvalid(key + "[" + std::to_string(points.size() - 1) + "]",
                 std::string("a point apart from ") + pointsKey() + "[0] (a lap goes back to its first point by itself)",
                 "the same point (" + formatNumber(points.back().x) + ", " + formatNumber(points.back().y) + ")");
}

std::unique_ptr<Trajectory> TrajectorySpec::make() const {
  validate();
  return type->make(values, points);
}

namespace {
/// The user's paths fitted last: a few entries, since each holds its points and its reference
/// (a recording of 100 000 samples: 9 MB with its spline and heading table; four: 36 MB).
struct FittedPaths {
  static constexpr std::size_t kEntries = 4;
  struct Entry {
    TrajectorySpec spec;
    std::shared_ptr<const Trajectory> reference;
  };
  std::mutex mutex;
  std::deque<Entry> entries;  // the most recently used first

  static bool same(const TrajectorySpec& a, const TrajectorySpec& b) {
    return a.type == b.type && a.values == b.values && a.points == b.points;
  }
  std::deque<Entry>::iterator position(const TrajectorySpec& spec) {  // under the lock
    return std::find_if(entries.begin(), entries.end(), [&](const Entry& e) { return same(e.spec, spec); });
  }
  std::shared_ptr<const Trajectory> find(const TrajectorySpec& spec) {
    const std::lock_guard lock(mutex);
    const auto it = position(spec);
    if (it == entries.end()) return nullptr;
    std::rotate(entries.begin(), it, std::next(it));  // to the front, allocating nothing
    return entries.front().reference;
  }
  /// Keeps `made` unless another thread fitted the same path meanwhile; returns the one kept.
  std::shared_ptr<const Trajectory> keep(const TrajectorySpec& spec, std::shared_ptr<const Trajectory> made) {
    Entry entry{spec, std::move(made)};  // the copy of the points made outside the lock
    const std::lock_guard lock(mutex);
    if (const auto it = position(spec); it != entries.end()) return it->reference;
    entries.push_front(std::move(entry));
    if (entries.size() > kEntries) entries.pop_back();
    return entries.front().reference;
  }
};

FittedPaths& fittedPaths() {
  // Never destroyed: no thread still running at exit can find it gone, and the process frees
  // its memory faster than its destructor would.
  static FittedPaths& paths = *new FittedPaths;
  return paths;
}
}  // namespace

std::shared_ptr<const Trajectory> TrajectorySpec::shared() const {
  if (type->points == PathPoints::None) return make();
  FittedPaths& cache = fittedPaths();
  if (std::shared_ptr<const Trajectory> kept = cache.find(*this)) return kept;
  // Fitted outside the lock: a long fit on one thread never holds up another path's look-up. A
  // path that cannot be fitted throws here and is not kept.
  return cache.keep(*this, make());
}

}  // namespace wmr
