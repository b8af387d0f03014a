#include "scenario/parameter_paths.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "io/scenario_io.hpp"
#include "support/paper_cases.hpp"

namespace wmr {
namespace {

using testing::loadPaperCase;

// The typed table is checked against the scenario file's JSON, the other way to address a number:
// every number the file writes is in the table and reads the same; every set through the table
// gives the scenario that setting the same key in the file and reading it gives.

/// Scenarios that between them hold every part: the shipped files, and circle-1 with every plant
/// effect, every disturbance part, encoders, the FOPID, a target MSE, and each path type.
std::vector<Scenario> everyKindOfScenario() {
  std::vector<Scenario> all;
  for (const auto& entry : std::filesystem::directory_iterator(WMR_SOURCE_SCENARIO_DIR))
    if (entry.path().extension() == ".json") all.push_back(loadScenarioFile(entry.path()));
  nlohmann::json j = scenarioToJson(loadPaperCase("circle-1"));
  j["name"] = "every-part";
  j["plant"] = nlohmann::json::parse(realisticPlantJson());
  j["plant"]["disturbance"] = {
      {"force_N", {{"constant", 0.01}, {"step", {{"at_s", 2.0}, {"value", 0.1}}}, {"sine", {{"amplitude", 0.02}, {"frequency_hz", 0.5}, {"phase_rad", 0.3}}}, {"noise", {{"std", 0.01}, {"bandwidth_hz", 5.0}}}}},
      {"torque_Nm", {{"step", {{"at_s", 1.0}, {"value", -0.001}}}}}};
  j["plant"]["actuator"]["no_load_speed_radps"] = 40.0;
  j["plant"]["sensing"]["encoder_counts_per_rev"] = 1024;
  j["controller"]["name"] = "fopid";
  j["controller"]["fractional"] = {{"lambda", 0.9}, {"mu", 1.1}, {"memory", 500}};
  j["target_mse"] = {{"x", 1e-3}, {"y", 2e-3}, {"theta", 3e-3}};
  all.push_back(scenarioFromJson(j));
  // corridor and oval-lap (shipped) are the waypoints and the lap; recorded-infinity the recording.
  for (const char* type : {"line", "infinity"}) {
    nlohmann::json k = scenarioToJson(loadPaperCase("circle-1"));
    k["name"] = std::string("path-") + type;
    k["trajectory"] = {{"type", type}};
    if (std::string(type) == "line") k["trajectory"] = {{"type", "line"}, {"start_x_m", 0.0}, {"start_y_m", 0.0}, {"heading_rad", 0.0}, {"speed_mps", 0.2}};
    if (std::string(type) == "infinity") k["trajectory"] = scenarioToJson(loadPaperCase("infinity-1"))["trajectory"];
    all.push_back(scenarioFromJson(k));
  }
  return all;
}

/// The numeric leaves of the file, as dotted keys, without the uncertainty (not a scenario number).
std::map<std::string, double> fileNumbers(const Scenario& s) {
  std::map<std::string, double> numbers;
  const nlohmann::json flat = scenarioToJson(s).flatten();
  for (auto it = flat.begin(); it != flat.end(); ++it) {
    if (!it.value().is_number()) continue;
    std::string key = it.key().substr(1);
    if (key.rfind("uncertainty/", 0) == 0 || key.find_first_of("0123456789") == 0) continue;
    if (key.find("/points/") != std::string::npos || key.find("/samples/") != std::string::npos) continue;
    for (char& c : key)
      if (c == '/') c = '.';
    numbers[key] = it.value().get<double>();
  }
  return numbers;
}

TEST(ParameterPathsTest, EveryNumberOfTheFileIsInTheTableAndReadsTheSame) {
  for (const Scenario& s : everyKindOfScenario()) {
    SCOPED_TRACE(s.name);
    std::map<std::string, double> typed;
    for (const ScenarioParameter& p : scenarioParameters(s)) {
      const std::optional<double> value = p.get(s);
      ASSERT_TRUE(value) << p.info.key;
      EXPECT_TRUE(typed.emplace(p.info.key, *value).second) << "twice in the table: " << p.info.key;
    }
    const std::map<std::string, double> file = fileNumbers(s);
    for (const auto& [key, value] : file) {
      ASSERT_TRUE(typed.count(key)) << "a number of the file missing from the table: " << key;
      EXPECT_EQ(typed.at(key), value) << key;
    }
    for (const auto& [key, value] : typed) {
      if (file.count(key)) continue;
      // Only what the file leaves out because it is implied: a plant's robot (the nominal one's
      // numbers) and a disturbance's zero constant.
      if (key.rfind("plant.robot.", 0) == 0) {
        EXPECT_EQ(value, file.at(key.substr(6))) << key;
        continue;
      }
      EXPECT_TRUE(key.ends_with(".constant") && value == 0.0) << "in the table, not in the file: " << key;
    }
  }
}

/// A value in the parameter's range, different from `now`.
double anotherValue(const ParameterInfo& info, double now) {
  if (info.range.whole) return now + 1.0 <= info.range.upper ? now + 1.0 : now - 1.0;
  if (info.key == "simulation.step_s") return now / 2.0;  // within T0 and dividing it differently
  if (info.key == "plant.sensing.delay_s") return 0.01;
  if (info.key.rfind("controller.fractional.", 0) == 0) return now == 1.5 ? 1.2 : 1.5;
  if (info.key == "plant.disturbance.force_N.noise.bandwidth_hz") return 2.5;
  return now == 0.0 ? 0.125 : now * 1.25;
}

TEST(ParameterPathsTest, ASetThroughTheTableIsTheFilesSettingOfTheSameKey) {
  std::size_t checked = 0;
  for (const Scenario& s : everyKindOfScenario()) {
    for (const ScenarioParameter& p : scenarioParameters(s)) {
      SCOPED_TRACE(s.name + " " + p.info.key);
      const double value = anotherValue(p.info, *p.get(s));
      Scenario typed = s;
      p.set(typed, value);
      EXPECT_EQ(*p.get(typed), value);
      nlohmann::json j = scenarioToJson(s);
      setScenarioNumber(j, p.info.key, value);
      const Scenario read = scenarioFromJson(j);
      EXPECT_EQ(scenarioToJson(typed), scenarioToJson(read));
      EXPECT_NO_THROW(typed.validate());
      ++checked;
    }
  }
  EXPECT_GT(checked, 400u);  // every kind of scenario, every number
}

TEST(ParameterPathsTest, AValueOutsideItsRangeIsRefusedByTheScenarioNamingTheKey) {
  for (const Scenario& s : everyKindOfScenario()) {
    for (const ScenarioParameter& p : scenarioParameters(s)) {
      SCOPED_TRACE(s.name + " " + p.info.key);
      const ValueRange& r = p.info.range;
      std::vector<double> outside = {std::nan("")};
      if (std::isfinite(r.lower)) outside.push_back(r.lower_open ? r.lower : std::nextafter(r.lower, -1e300));
      if (std::isfinite(r.upper)) outside.push_back(r.upper_open ? r.upper : std::nextafter(r.upper, 1e300));
      if (r.whole && std::isfinite(r.lower)) outside.push_back(r.lower + 0.5);
      for (double v : outside) {
        EXPECT_FALSE(r.contains(v)) << v;
        if (r.whole && !std::isfinite(v)) continue;  // a count cannot hold NaN: the file reader refuses it
        if (r.whole) continue;  // the struct holds a whole number: checked on reading (io), below
        Scenario bad = s;
        p.set(bad, v);
        try {
          bad.validate();
          ADD_FAILURE() << "accepted " << v;
        } catch (const std::invalid_argument& e) {
          EXPECT_EQ(std::string(e.what()).rfind(p.info.key + ":", 0), 0u) << e.what();
        }
      }
      if (r.whole) {
        for (double v : outside) {
          nlohmann::json j = scenarioToJson(s);
          setScenarioNumber(j, p.info.key, v);
          try {
            (void)scenarioFromJson(j);
            ADD_FAILURE() << "the file accepted " << v;
          } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(p.info.key), std::string::npos) << e.what();
          }
        }
      }
    }
  }
}

TEST(ParameterPathsTest, TheSampledKeysAreTheKeysAnUncertaintyMayName) {
  for (const Scenario& s : everyKindOfScenario()) {
    SCOPED_TRACE(s.name);
    const std::vector<std::string> typed = sampledKeys(s), file = uncertainKeys(s);
    std::set<std::string> expected(file.begin(), file.end());
    for (const std::string& k : typed)
      if (k.ends_with(".constant")) expected.insert(k);  // a zero constant the file leaves out
    EXPECT_EQ(std::set<std::string>(typed.begin(), typed.end()), expected);
  }
}

TEST(ParameterPathsTest, ARangeSaysWhatItHolds) {
  EXPECT_EQ(ValueRange::of(ValueRule::Positive).text(), "a number > 0");
  EXPECT_EQ(ValueRange::of(ValueRule::NonNegative).text(), "a number >= 0");
  EXPECT_EQ(ValueRange::of(ValueRule::FractionalOrder).text(), "a number in (0, 2)");
  EXPECT_EQ((ValueRange{1.0, 1e6, false, false, true}).text(), "a whole number 1 … 1e+06");
  EXPECT_TRUE(ValueRange::of(ValueRule::Positive).contains(1e-300));
  EXPECT_FALSE(ValueRange::of(ValueRule::Positive).contains(0.0));
  EXPECT_FALSE(ValueRange::of(ValueRule::Finite).contains(INFINITY));
  EXPECT_FALSE((ValueRange{1.0, 10.0, false, false, true}).contains(2.5));
}

TEST(ParameterPathsTest, AbsentPartsHaveNoParameters) {
  const Scenario ideal = loadPaperCase("circle-1");
  EXPECT_FALSE(findParameter(ideal, "plant.friction.coulomb_Nm"));
  EXPECT_FALSE(findParameter(ideal, "plant.seed"));
  EXPECT_FALSE(findParameter(ideal, "trajectory.speed_mps"));  // a circle has none
  EXPECT_FALSE(findParameter(ideal, "controller.fractional.mu"));
  ASSERT_TRUE(findParameter(ideal, "plant.robot.mass_kg"));
  // Setting the plant's robot gives it one: the nominal robot with that number changed.
  Scenario s = ideal;
  findParameter(s, "plant.robot.mass_kg")->set(s, 0.9);
  ASSERT_TRUE(s.plant.robot);
  EXPECT_EQ(s.plant.robot->mass_kg, 0.9);
  EXPECT_EQ(s.plant.robot->inertia_c_kgm2, ideal.robot.inertia_c_kgm2);
  EXPECT_EQ(s.robot.mass_kg, ideal.robot.mass_kg);
}

}  // namespace
}  // namespace wmr
