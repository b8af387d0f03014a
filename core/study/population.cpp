#include "study/population.hpp"

#include <stdexcept>

#include "common/demand.hpp"
#include "common/value_check.hpp"
#include "io/scenario_io.hpp"

namespace wmr {

Population samplePopulation(const Scenario& scenario, std::size_t count, std::uint64_t seed) {
  if (!scenario.uncertainty)
    throw std::invalid_argument(scenario.name + ": no uncertainty to sample (the scenario's \"uncertainty\", or --uncertain)");
  const UncertaintySettings& u = *scenario.uncertainty;
  if (count < 1 || count > kMaxSamples)
    throwInvalid("samples", "a whole number 1 … " + std::to_string(kMaxSamples), std::to_string(count));
  Population population;
  population.seed = seed;
  nlohmann::json nominal = scenarioToJson(scenario);
  nominal.erase("uncertainty");
  std::vector<double> centre;
  for (const UncertainParameter& p : u.parameters) {
    population.keys.push_back(p.key);
    const std::optional<double> value = scenarioNumberAt(nominal, p.key);
    WMR_DEMAND(value.has_value());  // checked when the scenario was read
    centre.push_back(*value);
  }
  const std::vector<std::vector<double>> unit = unitSamples(u.sampling, u.parameters.size(), count, seed);
  population.values.resize(count);
  population.scenarios.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    nlohmann::json j = nominal;
    for (std::size_t k = 0; k < u.parameters.size(); ++k) {
      const double value = u.parameters[k].distribution.valueAt(unit[i][k], centre[k]);
      population.values[i].push_back(value);
      setScenarioNumber(j, u.parameters[k].key, value);
    }
    if (j.contains("plant")) j["plant"]["seed"] = sampleNoiseSeed(seed, i);
    try {
      population.scenarios.push_back(scenarioFromJson(j));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(scenario.name + ": uncertainty sample " + std::to_string(i) + " (" +
                                  sampleText(population, i) + "): " + e.what());
    }
  }
  return population;
}

Population samplePopulation(const Scenario& scenario) {
  if (!scenario.uncertainty) return samplePopulation(scenario, 1, 0);  // throws: nothing to sample
  return samplePopulation(scenario, scenario.uncertainty->samples, scenario.uncertainty->seed);
}

std::string sampleText(const Population& population, std::size_t sample) {
  std::string text;
  for (std::size_t k = 0; k < population.keys.size() && k < population.values[sample].size(); ++k)
    text += (text.empty() ? "" : ", ") + population.keys[k] + " = " + formatNumber(population.values[sample][k]);
  return text;
}

}  // namespace wmr
