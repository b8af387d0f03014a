#pragma once
// A reference trajectory, paper section 3, eq. (15-20).

#include <memory>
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

/// Immutable and thread-safe: at() may be called from many threads at once.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual std::string type() const = 0;  ///< "circle", "infinity", "line"
  virtual ReferenceSample at(double t) const = 0;
};

}  // namespace wmr
