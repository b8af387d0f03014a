#include "model/robot_params.hpp"

#include "common/value_check.hpp"

namespace wmr {

void RobotParams::validate() const {
  requirePositive("robot.mass_kg", mass_kg);
  requirePositive("robot.inertia_c_kgm2", inertia_c_kgm2);
  requirePositive("robot.half_track_m", half_track_m);
  requirePositive("robot.wheel_radius_m", wheel_radius_m);
  requirePositive("robot.com_offset_m", com_offset_m);
}

}  // namespace wmr
