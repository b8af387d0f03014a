#pragma once
// A reference trajectory, paper section 3, eq. (15-20).

#include <memory>
#include <optional>
#include <string>

namespace wmr {

/// The reference robot at one time: pose, velocities and their rates.
struct ReferenceSample {
  double x = 0.0;          ///< x_r [m]
  double y = 0.0;          ///< y_r [m]
  double theta = 0.0;      ///< θ_r [rad], continuous (unwrapped) in time
  double v = 0.0;          ///< v_r = √(ẋ_r² + ẏ_r²) [m/s], eq. (19)
  double omega = 0.0;      ///< ω_r = (ÿ_r ẋ_r − ẍ_r ẏ_r)/(ẋ_r² + ẏ_r²) [rad/s], eq. (20)
  double v_dot = 0.0;      ///< v̇_r [m/s²]
  double omega_dot = 0.0;  ///< ω̇_r [rad/s²]
};

/// How long a user's path is, in metres and in time (what the window sums it up by).
struct PathExtent {
  enum class Kind {
    Path,       ///< through waypoints, from rest to rest: ends at end_s
    Lap,        ///< closed, lap after lap: never ends; a lap at speed takes lap_s
    Recording,  ///< recorded samples: ends at end_s; no length
  };
  Kind kind = Kind::Path;
  double length_m = 0.0;  ///< the path, or one lap (0 for a recording)
  double end_s = 0.0;     ///< when the reference is at the path's end (a lap: +inf)
  double lap_s = 0.0;     ///< a lap at speed (a lap only)
};

/// Immutable and thread-safe: at() may be called from many threads at once.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual std::string type() const = 0;  ///< "circle", "infinity", "line"
  virtual ReferenceSample at(double t) const = 0;
  /// A user's path's length and time; none for the paper's shapes (they go on for ever).
  virtual std::optional<PathExtent> extent() const { return std::nullopt; }
};

}  // namespace wmr
