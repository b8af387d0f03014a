#pragma once
// The per-sample record of a run: one row per controller sample t_k, holding the state *before*
// τ_k acts (docs/model.md §7) and the command computed from it.

#include <array>
#include <string_view>
#include <vector>

namespace wmr {

struct Sample {
  double t;                  ///< t_k = k T0 [s]
  double x, y, theta;        ///< robot pose [m, m, rad] (θ unwrapped, as integrated)
  double x_r, y_r, theta_r;  ///< reference pose [m, m, rad]
  double e1, e2, e3;         ///< eq. (21) [m, m, rad]; e3 wrapped into (−π, π]
  double v, omega;           ///< actual body velocities [m/s, rad/s]
  double v_c, omega_c;       ///< commanded velocities V_c of eq. (22) [m/s, rad/s]
  double tau_r, tau_l;       ///< held wheel torques [N·m] (0 for the kinematic controller)
  double lyapunov;           ///< V* of docs/model.md §4 [m²]
  // What the controller read and asked for (docs/model.md §10); without plant.sensing the
  // measured values are the true ones, without plant.actuator the command is the torque held.
  double x_meas, y_meas, theta_meas;  ///< measured pose [m, m, rad]
  double v_meas, omega_meas;          ///< measured velocities [m/s, rad/s]
  double tau_r_cmd, tau_l_cmd;        ///< commanded torques before the drive's limits [N·m]
};

/// Column names in Sample's order: exactly the CSV header of a run.
inline constexpr std::array<std::string_view, 17> kSampleColumns = {
    "t", "x", "y", "theta", "x_r", "y_r", "theta_r", "e1", "e2", "e3",
    "v", "omega", "v_c", "omega_c", "tau_r", "tau_l", "lyapunov"};
/// The columns a run on a plant with effects adds (docs/model.md §10), in Sample's order.
inline constexpr std::array<std::string_view, 7> kPlantColumns = {
    "x_meas", "y_meas", "theta_meas", "v_meas", "omega_meas", "tau_r_cmd", "tau_l_cmd"};
static_assert(sizeof(Sample) == (kSampleColumns.size() + kPlantColumns.size()) * sizeof(double));

/// The sample's values in kSampleColumns order.
inline std::array<double, kSampleColumns.size()> sampleValues(const Sample& s) {
  return {s.t, s.x, s.y, s.theta, s.x_r, s.y_r, s.theta_r, s.e1, s.e2, s.e3,
          s.v, s.omega, s.v_c, s.omega_c, s.tau_r, s.tau_l, s.lyapunov};
}

inline std::array<double, kPlantColumns.size()> plantValues(const Sample& s) {
  return {s.x_meas, s.y_meas, s.theta_meas, s.v_meas, s.omega_meas, s.tau_r_cmd, s.tau_l_cmd};
}

struct RunLog {
  std::vector<Sample> samples;
};

}  // namespace wmr
