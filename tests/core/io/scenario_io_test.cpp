#include "io/scenario_io.hpp"

#include "io/json_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/paper_cases.hpp"

namespace wmr {
namespace {

using nlohmann::json;
using testing::kPaperCaseNames;
using testing::loadPaperCase;

json validScenario() { return scenarioToJson(loadPaperCase("circle-1")); }

std::string errorOf(const json& j) {
  return testing::invalidArgumentMessage([&] { scenarioFromJson(j); });
}

TEST(ScenarioIoTest, ShippedCasesHoldThePapersSetUp) {
  const Scenario c1 = loadPaperCase("circle-1");
  EXPECT_EQ(c1.name, "circle-1");
  EXPECT_EQ(c1.trajectory.typeName(), "circle");
  EXPECT_DOUBLE_EQ(c1.initial.x_m, 2.5);
  EXPECT_DOUBLE_EQ(c1.initial.theta_rad, std::numbers::pi);
  EXPECT_DOUBLE_EQ(c1.simulation.duration_s, 20 * std::numbers::pi);
  ASSERT_TRUE(c1.paper_mse.has_value());
  EXPECT_DOUBLE_EQ(c1.paper_mse->x, 1.94786921055269e-3);

  const Scenario i2 = loadPaperCase("infinity-2");
  EXPECT_DOUBLE_EQ(i2.initial.theta_rad, std::numbers::pi / 6);  // docs/model.md §3, a choice: Table 3's π/6
  const Scenario l2 = loadPaperCase("line-2");
  EXPECT_EQ(l2.trajectory.typeName(), "line");
  EXPECT_DOUBLE_EQ(l2.simulation.duration_s, 60.0);
  EXPECT_DOUBLE_EQ(l2.paper_mse->y, 2.43976564719479e-2);
  for (const std::string& name : kPaperCaseNames) {
    const Scenario s = loadPaperCase(name);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.simulation.sample_period_s, 0.1);
    EXPECT_EQ(s.initial.v_mps, 0.0);
    EXPECT_TRUE(s.paper_mse.has_value());
  }
}

TEST(ScenarioIoTest, JsonRoundTripKeepsEveryValue) {
  const Scenario a = loadPaperCase("infinity-1");
  const Scenario b = scenarioFromJson(scenarioToJson(a));
  EXPECT_EQ(scenarioToJson(a), scenarioToJson(b));
  EXPECT_EQ(b.gains, a.gains);
}

// docs/model.md §10: the plant object reads with its defaults, writes back whole and reads again to
// the same scenario; plant.robot's missing keys are the nominal robot's; an empty plant is none.
TEST(ScenarioIoTest, ThePlantRoundTripsWithItsDefaults) {
  nlohmann::json j = scenarioToJson(testing::loadPaperCase("circle-1"));
  j["plant"] = nlohmann::json::parse(realisticPlantJson());
  j["plant"]["disturbance"]["torque_Nm"]["sine"] = {{"amplitude", 0.002}, {"frequency_hz", 0.5}};
  const Scenario s = scenarioFromJson(j);
  ASSERT_TRUE(s.plant.robot && s.plant.friction && s.plant.disturbance && s.plant.actuator && s.plant.sensing);
  EXPECT_EQ(s.plant.robot->mass_kg, 0.78);
  EXPECT_EQ(s.plant.robot->half_track_m, s.robot.half_track_m);  // left out: the nominal's
  EXPECT_EQ(s.plant.friction->smoothing_radps, FrictionParams{}.smoothing_radps);  // left out: the default
  EXPECT_EQ(s.plant.disturbance->torque_Nm.sine->phase_rad, 0.0);
  EXPECT_EQ(s.plant.disturbance->force_N.noise->bandwidth_hz, 2.0);
  EXPECT_EQ(*s.plant.sensing->encoder_counts_per_rev, 1200.0);
  const nlohmann::json written = scenarioToJson(s);
  EXPECT_EQ(scenarioFromJson(written).plant, s.plant);
  EXPECT_EQ(scenarioToJson(scenarioFromJson(written)), written);
  // An empty plant, or none, is the ideal robot, written without the key.
  j["plant"] = nlohmann::json::object();
  EXPECT_FALSE(scenarioFromJson(j).plant.any());
  EXPECT_FALSE(scenarioToJson(scenarioFromJson(j)).contains("plant"));
  // Strict like every part: an unknown key and a value out of range name their path.
  j["plant"] = {{"friction", {{"coulomb", 1}}}};
  EXPECT_NE(testing::invalidArgumentMessage([&] { scenarioFromJson(j); }).find("plant.friction.coulomb: unknown key"),
            std::string::npos);
  j["plant"] = {{"sensing", {{"encoder_counts_per_rev", 0.5}}}};
  EXPECT_EQ(testing::invalidArgumentMessage([&] { scenarioFromJson(j); }),
            "plant.sensing.encoder_counts_per_rev: expected a whole number 1 … 1e9, got 0.5");
  j["plant"] = {{"seed", -1}};
  EXPECT_EQ(testing::invalidArgumentMessage([&] { scenarioFromJson(j); }), "plant.seed: expected a whole number 0 … 2^53, got -1");
}

TEST(ScenarioIoTest, OutOfRangeValueNamesTheKeyPath) {
  json j = validScenario();
  j["trajectory"]["period_s"] = -3;
  EXPECT_EQ(errorOf(j), "trajectory.period_s: expected a number > 0, got -3");
  j = validScenario();
  j["robot"]["mass_kg"] = -0.5;
  EXPECT_EQ(errorOf(j), "robot.mass_kg: expected a number > 0, got -0.5");
  j = validScenario();
  j["controller"]["gains"]["k3"] = 0;
  EXPECT_EQ(errorOf(j), "controller.gains.k3: expected a number > 0, got 0");
  j = validScenario();
  j["simulation"]["sample_period_s"] = 0;
  EXPECT_EQ(errorOf(j), "simulation.sample_period_s: expected a number > 0, got 0");
}

TEST(ScenarioIoTest, WrongTypeNamesTheKeyAndTheValue) {
  json j = validScenario();
  j["initial"]["x_m"] = "2.5";
  EXPECT_EQ(errorOf(j), "initial.x_m: expected a number, got \"2.5\"");
  j = validScenario();
  j["robot"] = 3;
  EXPECT_EQ(errorOf(j), "robot: expected an object, got 3");
  j = validScenario();
  j["controller"]["name"] = 7;
  EXPECT_EQ(errorOf(j), "controller.name: expected a string, got 7");
}

TEST(ScenarioIoTest, MissingFieldIsNamed) {
  json j = validScenario();
  j["trajectory"].erase("radius_m");
  EXPECT_EQ(errorOf(j), "trajectory.radius_m: missing (expected a number)");
  j = validScenario();
  j.erase("initial");
  EXPECT_EQ(errorOf(j), "initial: missing (expected an object)");
  j = validScenario();
  j["controller"]["gains"].erase("Kd");
  EXPECT_EQ(errorOf(j), "controller.gains.Kd: missing (expected a number)");
}

TEST(ScenarioIoTest, UnknownKeyIsAnErrorNotASilentDefault) {
  json j = validScenario();
  j["simulation"]["duraton_s"] = 10;
  EXPECT_EQ(errorOf(j).rfind("simulation.duraton_s: unknown key (expected one of", 0), 0u) << errorOf(j);
  j = validScenario();
  j["colour"] = "red";
  EXPECT_EQ(errorOf(j).rfind("colour: unknown key", 0), 0u);
}

TEST(ScenarioIoTest, BadEnumerationsAndNamesAreRejected) {
  json j = validScenario();
  j["trajectory"] = {{"type", "spiral"}};
  EXPECT_EQ(errorOf(j), "trajectory.type: expected circle, infinity, line, waypoints, lap or recorded, got \"spiral\"");
  j = validScenario();
  j["simulation"]["integrator"] = "euler";
  EXPECT_EQ(errorOf(j), "simulation.integrator: expected rk4 or rk45, got 'euler'");
  j = validScenario();
  j["controller"]["name"] = "lqr";
  EXPECT_EQ(errorOf(j).rfind("controller.name: expected one of paper-pid", 0), 0u);
  j = validScenario();
  j["name"] = "../evil";
  EXPECT_EQ(errorOf(j).rfind("name: expected letters, digits", 0), 0u);
}

TEST(ScenarioIoTest, OptionalKeysTakeTheirDocumentedDefaults) {
  json j = validScenario();
  j["simulation"].erase("step_s");
  j["simulation"].erase("divergence");
  j["simulation"].erase("rel_tol");
  j.erase("paper_mse");
  const Scenario s = scenarioFromJson(j);
  EXPECT_EQ(s.simulation.step_s, kDefaultStep);
  EXPECT_EQ(s.simulation.limits.max_speed_mps, DivergenceLimits{}.max_speed_mps);
  EXPECT_FALSE(s.paper_mse.has_value());
}

TEST(ScenarioIoTest, FileErrorsArePrefixedWithTheFileName) {
  const auto dir = std::filesystem::temp_directory_path() / "wmr_scenario_io_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "broken.json";
  std::ofstream(file) << "{ \"name\": \"x\", ";
  const std::string parse_error = testing::invalidArgumentMessage([&] { loadScenarioFile(file); });
  EXPECT_EQ(parse_error.rfind(file.string() + ": not valid JSON", 0), 0u) << parse_error;
  json j = validScenario();
  j["initial"]["v_mps"] = nullptr;
  std::ofstream(file, std::ios::trunc) << j.dump();
  EXPECT_EQ(testing::invalidArgumentMessage([&] { loadScenarioFile(file); }),
            file.string() + ": initial.v_mps: expected a number, got null");
  EXPECT_THROW(loadScenarioFile(dir / "absent.json"), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

TEST(ScenarioIoTest, AReportIsASourceOfTheScenariosItsCasesRan) {
  const auto dir = std::filesystem::temp_directory_path() / "wmr_scenario_io_report_test";
  std::filesystem::create_directories(dir);
  Scenario one = loadPaperCase("circle-1"), two = loadPaperCase("line-2");
  one.gains.k1 = 0.75;  // tuned: a report's scenario holds the gains as run
  json report = {{"program", "wmr-tuner"}, {"version", "x"}, {"cases", json::array()}};
  for (const Scenario* s : {&one, &two})
    report["cases"].push_back({{"name", s->name}, {"gains", gainsToJson(s->gains)}, {"scenario", scenarioToJson(*s)}});
  const auto file = dir / "report.json";
  std::ofstream(file) << report.dump();
  const std::vector<Scenario> read = loadScenarioSource(file);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(scenarioToJson(read[0]), scenarioToJson(one));
  EXPECT_EQ(read[0].gains.k1, 0.75);
  EXPECT_EQ(scenarioToJson(read[1]), scenarioToJson(two));
  // The window opens one scenario: a report of one case is one, of two is refused naming them.
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)loadScenarioFile(file); }),
            file.string() + ": expected one scenario, got a report of 2 cases (circle-1, line-2; a headless --scenario "
                            "runs them all)");
  report["cases"].erase(1);
  std::ofstream(file, std::ios::trunc) << report.dump();
  EXPECT_EQ(scenarioToJson(loadScenarioFile(file)), scenarioToJson(one));
  // A case without its scenario, and an empty report.
  report["cases"][0].erase("scenario");
  std::ofstream(file, std::ios::trunc) << report.dump();
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)loadScenarioSource(file); }),
            file.string() + ": cases[0].scenario: expected the scenario the case ran, as a report writes it, got none");
  report["cases"] = json::array();
  std::ofstream(file, std::ios::trunc) << report.dump();
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)loadScenarioSource(file); }),
            file.string() + ": cases: expected a list of a report's cases, at least one, got []");
  std::filesystem::remove_all(dir);
}

TEST(JsonReaderTest, AnOverflowingNumberOrADeepNestingIsOneClearError) {
  // Found by fuzzing: nlohmann reports 1e400 as out_of_range, not as a parse error.
  EXPECT_NE(testing::invalidArgumentMessage([] { (void)parseJsonText(R"({"radius_m": 1e400})"); }).find("not valid JSON"),
            std::string::npos);
  EXPECT_EQ(testing::invalidArgumentMessage([] { (void)parseJsonText(std::string(65, '[') + std::string(65, ']')); }),
            "nested deeper than 64 levels (the files of this program need fewer than 10)");
  EXPECT_EQ(testing::invalidArgumentMessage([] { (void)parseJsonText(std::string(64, '[') + std::string(64, ']')); }),
            "(no exception)");
}

// --set KEY.PATH=VALUE: any key of the scenario file, through the same strict reader.
TEST(ScenarioIoTest, SettingsChangeExactlyTheKeysTheyNameAndReadBackStrictly) {
  const Scenario base = loadPaperCase("circle-1");
  const Scenario s = applyScenarioSettings(
      base, {parseScenarioSetting("robot.mass_kg=0.8"), parseScenarioSetting("simulation.integrator=rk45"),
             parseScenarioSetting("controller.gains.k1=2.5"), parseScenarioSetting("name=\"heavier\""),
             parseScenarioSetting("robot.mass_kg=0.9")});  // in order: the last one wins
  EXPECT_EQ(s.robot.mass_kg, 0.9);
  EXPECT_EQ(s.simulation.integrator, Integrator::Rk45);
  EXPECT_EQ(s.gains.k1, 2.5);
  EXPECT_EQ(s.name, "heavier");
  // Everything else as it was.
  Scenario expected = base;
  expected.robot.mass_kg = 0.9;
  expected.simulation.integrator = Integrator::Rk45;
  expected.gains.k1 = 2.5;
  expected.name = "heavier";
  EXPECT_EQ(scenarioToJson(s), scenarioToJson(expected));
  // A whole object as JSON.
  const Scenario line = applyScenarioSettings(
      base, {parseScenarioSetting(R"(trajectory={"type":"line","start_x_m":0,"start_y_m":0,"heading_rad":0,"speed_mps":0.2})")});
  EXPECT_EQ(line.trajectory.typeName(), "line");
  EXPECT_EQ(applyScenarioSettings(base, {}).robot.mass_kg, base.robot.mass_kg);
}

// Settings of numbers only are set through the parameter table (no JSON): the case they give is
// the file's with the same keys. As in a file, a plant robot's keys not set are the nominal
// robot's, whatever the order of the settings.
TEST(ScenarioIoTest, NumberSettingsGiveTheCaseAFileWithTheSameKeysGives) {
  const Scenario base = loadPaperCase("circle-1");
  const std::vector<ScenarioSetting> settings{
      parseScenarioSetting("robot.mass_kg=0.8"), parseScenarioSetting("plant.robot.inertia_c_kgm2=2e-5"),
      parseScenarioSetting("robot.mass_kg=0.9"), parseScenarioSetting("controller.gains.k1=2.5"),
      parseScenarioSetting("initial.theta_rad=-0.25"), parseScenarioSetting("simulation.step_s=0.005")};
  const Scenario s = applyScenarioSettings(base, settings);
  nlohmann::json file = scenarioToJson(base);
  file["robot"]["mass_kg"] = 0.9;
  file["plant"]["robot"] = {{"inertia_c_kgm2", 2e-5}};
  file["controller"]["gains"]["k1"] = 2.5;
  file["initial"]["theta_rad"] = -0.25;
  file["simulation"]["step_s"] = 0.005;
  EXPECT_EQ(scenarioToJson(s), scenarioToJson(scenarioFromJson(file)));
  ASSERT_TRUE(s.plant.robot);
  EXPECT_EQ(s.plant.robot->mass_kg, 0.9);
  // A number the case then refuses (a step longer than T0) is named as a file's would be.
  EXPECT_EQ(testing::invalidArgumentMessage([&] { applyScenarioSettings(base, {parseScenarioSetting("simulation.step_s=0.3")}); }),
            testing::invalidArgumentMessage([&] {
              nlohmann::json j = scenarioToJson(base);
              j["simulation"]["step_s"] = 0.3;
              (void)scenarioFromJson(j);
            }).insert(0, "--set simulation.step_s=0.3: "));
}

TEST(ScenarioIoTest, ABadSettingIsOneMessageNamingTheSettingAndTheKey) {
  const Scenario base = loadPaperCase("circle-1");
  const auto applyError = [&](const std::string& text) {
    return testing::invalidArgumentMessage([&] { applyScenarioSettings(base, {parseScenarioSetting(text)}); });
  };
  EXPECT_EQ(applyError("robot.mas_kg=1"),
            "--set robot.mas_kg=1: robot.mas_kg: unknown key (expected one of com_offset_m, half_track_m, "
            "inertia_c_kgm2, mass_kg, wheel_radius_m)");
  EXPECT_EQ(applyError("robot.mass_kg=-1"), "--set robot.mass_kg=-1: robot.mass_kg: expected a number > 0, got -1");
  EXPECT_EQ(applyError("robot.mass_kg=heavy"), "--set robot.mass_kg=heavy: robot.mass_kg: expected a number, got \"heavy\"");
  EXPECT_EQ(applyError("robot.mass_kg.x=1"), "--set robot.mass_kg.x=1: robot.mass_kg is 0.65, not an object with keys");
  EXPECT_NE(applyError("plan.robot.mass_kg=1").find("plan: unknown key"), std::string::npos) << applyError("plan.robot.mass_kg=1");
  EXPECT_EQ(applyError("plant.robot.mass=1"),
            "--set plant.robot.mass=1: plant.robot.mass: unknown key (expected one of com_offset_m, half_track_m, "
            "inertia_c_kgm2, mass_kg, wheel_radius_m)");
  EXPECT_EQ(applyError("plant.robot.mass_kg=0"),
            "--set plant.robot.mass_kg=0: plant.robot.mass_kg: expected a number > 0, got 0");
  EXPECT_EQ(applyError("plant.sensing.delay_s=0.2"),
            "--set plant.sensing.delay_s=0.2: plant.sensing.delay_s: expected at most one sample period, 0.1 s, got 0.2");
  const auto parseError = [](const std::string& text) {
    return testing::invalidArgumentMessage([&] { parseScenarioSetting(text); });
  };
  EXPECT_EQ(parseError("robot.mass_kg"), "--set: expected KEY.PATH=VALUE (e.g. robot.mass_kg=0.8): no '=', got 'robot.mass_kg'");
  EXPECT_NE(parseError("=1").find("letters, digits and '_'"), std::string::npos);
  EXPECT_NE(parseError("robot..mass_kg=1").find("letters, digits and '_'"), std::string::npos);
  EXPECT_NE(parseError("robot.mass kg=1").find("letters, digits and '_'"), std::string::npos);
  EXPECT_NE(parseError("robot.mass_kg=").find("an empty VALUE"), std::string::npos);
  EXPECT_NE(parseError("a.b.c.d.e.f.g.h.i=1").find("at most 8 levels"), std::string::npos);
  EXPECT_EQ(parseError("trajectory.radius_m=1e400"), "--set trajectory.radius_m: expected a number of magnitude <= 1.8e308 (a double's largest), got '1e400'");
  EXPECT_EQ(parseError("controller.gains.k1=5x"), "--set controller.gains.k1: expected a decimal number such as 0.5, -3 or 5e-5, got '5x'");
  EXPECT_EQ(parseError(R"(trajectory={"type":"line",start_x_m:1})").rfind("--set trajectory: the VALUE is not valid JSON", 0), 0u)
      << parseError(R"(trajectory={"type":"line",start_x_m:1})");
  // Of several settings, the message names the last one on the key at fault.
  const std::string several = testing::invalidArgumentMessage([&] {
    applyScenarioSettings(base, {parseScenarioSetting("robot.mass_kg=0.8"), parseScenarioSetting("robot.mass_kg=x"),
                                 parseScenarioSetting("robot.half_track_m=0.1")});
  });
  EXPECT_EQ(several, "--set robot.mass_kg=x: robot.mass_kg: expected a number, got \"x\"");
}

// Numbers as --gains takes them, and null to remove an optional key.
TEST(ScenarioIoTest, SettingsTakeLooseNumbersAndNullRemovesAKey) {
  EXPECT_EQ(parseScenarioSetting("controller.gains.k1=.5").value, 0.5);
  EXPECT_EQ(parseScenarioSetting("controller.gains.k1=+0.5").value, 0.5);
  EXPECT_EQ(parseScenarioSetting("controller.gains.k1=5.").value, 5.0);
  EXPECT_EQ(parseScenarioSetting("controller.gains.k1=-2e-3").value, -2e-3);
  EXPECT_EQ(parseScenarioSetting("simulation.integrator=rk45").value, "rk45");
  const Scenario base = loadPaperCase("circle-1");
  ASSERT_TRUE(base.paper_mse.has_value());
  const Scenario without = applyScenarioSettings(base, {parseScenarioSetting("paper_mse=null")});
  EXPECT_FALSE(without.paper_mse.has_value()) << "no comparison with the paper for a changed case";
  EXPECT_EQ(testing::invalidArgumentMessage([&] { applyScenarioSettings(base, {parseScenarioSetting("robot.mass_kg=null")}); }),
            "--set robot.mass_kg=null: robot.mass_kg: missing (expected a number)");
}

}  // namespace
}  // namespace wmr
