#pragma once
// A population of sampled robots (docs/model.md §11): the scenario with each uncertain setting
// replaced by its sample's value, and its plant noise drawn from the sample's own seed.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace wmr {

struct Population {
  std::vector<std::string> keys;            ///< the uncertain settings, in the scenario's order
  std::vector<std::vector<double>> values;  ///< per sample, per key
  std::vector<Scenario> scenarios;          ///< per sample; none carries an uncertainty of its own
  std::uint64_t seed = 0;                   ///< what it was drawn with
  std::size_t size() const { return scenarios.size(); }
};

/// `count` samples of the scenario's uncertainty (which it must have) drawn with `seed`. Sample i's plant.seed is sampleNoiseSeed(seed, i). Throws std::invalid_argument "CASE:
/// uncertainty sample I (KEY = VALUE, …): FIELD: …" when a sample is not a valid scenario (a
/// normal mass drawn below zero).
Population samplePopulation(const Scenario& scenario, std::size_t count, std::uint64_t seed);

/// The scenario's own population: its uncertainty's sample count and seed.
Population samplePopulation(const Scenario& scenario);

/// "robot.mass_kg = 0.71, plant.friction.coulomb_Nm = 0.0021": sample i's values, for messages.
std::string sampleText(const Population& population, std::size_t sample);

}  // namespace wmr
