#include "study/population.hpp"

#include <stdexcept>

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
  // Checked when a scenario is read; checked again for one built in code (the window's panels).
  checkUncertainKeys(nominal, u);
  std::vector<double> centre;
  // robot.KEY changes the controller's model and the simulated robot alike: where the plant has
  // a robot of its own whose KEY is the nominal one (a key its file left out, or set equal), that
  // KEY follows the sample too.
  std::vector<bool> follows;
  for (const UncertainParameter& p : u.parameters) {
    population.keys.push_back(p.key);
    centre.push_back(*scenarioNumberAt(nominal, p.key));
    bool plant_follows = false;
    if (p.key.rfind("robot.", 0) == 0 && nominal.contains("plant") && nominal["plant"].contains("robot")) {
      const std::optional<double> own = scenarioNumberAt(nominal, "plant." + p.key);
      plant_follows = own && *own == centre.back();
    }
    follows.push_back(plant_follows);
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
      if (follows[k]) setScenarioNumber(j, "plant." + u.parameters[k].key, value);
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
  const std::optional<UncertaintySettings>& u = scenario.uncertainty;  // none: the call below says so
  return samplePopulation(scenario, u ? u->samples : 1, u ? u->seed : 0);
}

std::string sampleText(const Population& population, std::size_t sample) {
  std::string text;
  for (std::size_t k = 0; k < population.keys.size() && k < population.values[sample].size(); ++k)
    text += (text.empty() ? "" : ", ") + population.keys[k] + " = " + formatNumber(population.values[sample][k]);
  return text;
}

}  // namespace wmr
