// libFuzzer target: a recorded trajectory's CSV text through the real reader, and what reads
// through the spline fits (interpolating, and smoothed by the input's first byte). A recording
// that reads must give a reference that is finite everywhere or be refused with one message.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "io/recorded_csv.hpp"
#include "scenario/registry.hpp"
#include "trajectory/trajectory_type.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const double smoothing[] = {0.0, 0.5, 2.0, 1e-300, 1e300};
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    wmr::TrajectorySpec spec = wmr::TrajectorySpec::defaults(wmr::builtinRegistry().trajectory("recorded", "fuzz"));
    spec.points = wmr::parseRecordedCsv(text, "fuzz.csv");
    spec.set("smoothing_s", smoothing[data[0] % 5]);
    const auto reference = spec.make();
    const double end = spec.points.back().t - spec.points.front().t;
    for (int k = 0; k <= 16; ++k) {
      const wmr::ReferenceSample r = reference->at(end * k / 16.0);
      const double values[] = {r.x, r.y, r.theta, r.v, r.omega, r.v_dot, r.omega_dot};
      for (const double v : values)
        if (!std::isfinite(v)) __builtin_trap();  // a made reference is finite
    }
  } catch (const std::invalid_argument&) {
    // One clear line for the user: what a bad recording must give.
  }
  return 0;
}
