#pragma once
// Physical parameters of the differential-drive robot, the paper's Table 2.

namespace wmr {

struct RobotParams {
  double mass_kg = 0.65;            ///< m [kg]
  double inertia_c_kgm2 = 3.6e-5;   ///< I_c about the centre of mass [kg·m²] (Table 2: 0.36 kg·cm²)
  double half_track_m = 0.105;      ///< L, half the distance between the wheels [m]
  double wheel_radius_m = 0.033;    ///< r [m]
  double com_offset_m = 0.03;       ///< d, centre of mass ahead of the wheel axis [m]

  /// I = I_c + m d², eq. (13) [kg·m²]. docs/model.md §1, a choice: Table 2's I is I_c, taken literally.
  double inertia() const { return inertia_c_kgm2 + mass_kg * com_offset_m * com_offset_m; }

  /// Throws std::invalid_argument naming the first field that is not finite and > 0,
  /// e.g. "robot.mass_kg: expected a number > 0, got -1" (PREFIX.mass_kg for another prefix).
  void validate(const char* prefix = "robot") const;
  bool operator==(const RobotParams&) const = default;
};

}  // namespace wmr
