#include "model/robot_params.hpp"

#include <string>

#include "common/value_check.hpp"

namespace wmr {

void RobotParams::validate(const char* prefix) const {
  const std::string p = std::string(prefix) + ".";
  requirePositive(p + "mass_kg", mass_kg);
  requirePositive(p + "inertia_c_kgm2", inertia_c_kgm2);
  requirePositive(p + "half_track_m", half_track_m);
  requirePositive(p + "wheel_radius_m", wheel_radius_m);
  requirePositive(p + "com_offset_m", com_offset_m);
}

}  // namespace wmr
