#pragma once
// What the controller reads at each sample (docs/model.md §10): the true state, or with
// plant.sensing the pose plus Gaussian noise and the velocities from quantised wheel encoders
// (counts per period, the nominal geometry) plus Gaussian noise. One Sensor per run: it keeps the
// encoders' previous counts. Noise is a pure function of (seed, channel, k).

#include <array>
#include <cstddef>
#include <cstdint>

#include "model/plant_settings.hpp"
#include "model/robot_dynamics.hpp"

namespace wmr {

class Sensor {
 public:
  /// params == nullptr: the controller reads the true state. `plant` is the robot that rolls (its
  /// wheels turn the encoders), `nominal` the one the controller assumes (it converts the counts).
  Sensor(const SensingParams* params, std::uint64_t seed, const RobotParams& nominal, const RobotParams& plant,
         const PlantState& initial, double sample_period_s);

  bool active() const { return params_ != nullptr; }
  /// The measured state at sample k (k = 0, 1, … in order).
  PlantState measure(std::size_t k, const PlantState& truth);

 private:
  std::array<double, 2> counts(const PlantState& s) const;  // whole counts of the right, left wheel

  const SensingParams* params_;
  std::uint64_t seed_;
  RobotParams nominal_, plant_;
  double theta0_;
  double period_;
  std::array<double, 2> previous_{};
};

}  // namespace wmr
