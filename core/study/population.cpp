#include "study/population.hpp"

#include <stdexcept>

#include "common/value_check.hpp"
#include "io/scenario_io.hpp"
#include "scenario/parameter_paths.hpp"

namespace wmr {

Population samplePopulation(const Scenario& scenario, std::size_t count, std::uint64_t seed) {
  if (!scenario.uncertainty)
    throw std::invalid_argument(scenario.name + ": no uncertainty to sample (the scenario's \"uncertainty\", or --uncertain)");
  const UncertaintySettings& u = *scenario.uncertainty;
  if (count < 1 || count > kMaxSamples)
    throwInvalid("samples", "a whole number 1 … " + std::to_string(kMaxSamples), std::to_string(count));
  Population population;
  population.seed = seed;
  Scenario nominal = scenario;
  nominal.uncertainty.reset();
  // Checked when a scenario is read; checked again for one built in code (the window's panels).
  checkUncertainKeys(nominal, u);
  // Each key's typed accessor (scenario/parameter_paths.hpp), and the value it is drawn around.
  std::vector<ScenarioParameter> parameters;
  std::vector<double> centre;
  // robot.KEY changes the controller's model and the simulated robot alike: where the plant has
  // a robot of its own whose KEY is the nominal one (a key its file left out, or set equal), that
  // KEY follows the sample too.
  std::vector<std::optional<ScenarioParameter>> follows;
  for (const UncertainParameter& p : u.parameters) {
    population.keys.push_back(p.key);
    parameters.push_back(*findParameter(nominal, p.key));
    centre.push_back(*parameters.back().get(nominal));
    std::optional<ScenarioParameter> plant_follows;
    if (p.key.rfind("robot.", 0) == 0 && nominal.plant.robot) {
      std::optional<ScenarioParameter> own = findParameter(nominal, "plant." + p.key);
      if (own && own->get(nominal) == centre.back()) plant_follows = std::move(own);
    }
    follows.push_back(std::move(plant_follows));
  }
  const std::vector<std::vector<double>> unit = unitSamples(u.sampling, u.parameters.size(), count, seed);
  population.values.resize(count);
  population.scenarios.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    Scenario sample = nominal;
    for (std::size_t k = 0; k < u.parameters.size(); ++k) {
      const double value = u.parameters[k].distribution.valueAt(unit[i][k], centre[k]);
      population.values[i].push_back(value);
      parameters[k].set(sample, value);
      if (follows[k]) follows[k]->set(sample, value);
    }
    if (sample.plant.any()) sample.plant.seed = sampleNoiseSeed(seed, i);
    try {
      sample.validate();
      // A user's path is fitted as the file reader fits it, so that a sample it cannot make smooth
      // is named here (a sampled speed or acceleration changes the fit).
      if (sample.trajectory.type->points != PathPoints::None) (void)sample.trajectory.shared();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(scenario.name + ": uncertainty sample " + std::to_string(i) + " (" +
                                  sampleText(population, i) + "): " + e.what());
    }
    population.scenarios.push_back(std::move(sample));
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
