// A plant effect as a module (model/plant_effect.hpp), shown by two test-only effects registered
// by one line each: a drag on the body, and a viscous friction at the wheels. Nothing else of the
// program knows them, yet the file's reader and writer, the parameter table (--set, uncertainty),
// the reports and the plant's right-hand side take them.

#include <gtest/gtest.h>

#include "io/scenario_io.hpp"
#include "io/scenario_settings.hpp"
#include "io/uncertainty_io.hpp"
#include "model/plant.hpp"
#include "scenario/case_run.hpp"
#include "scenario/parameter_paths.hpp"
#include "support/paper_cases.hpp"
#include "support/test_effects.hpp"

namespace wmr {
namespace {

using namespace state_index;
using testing::registryWithTestEffects;

Scenario withPlant(const std::string& plant_json) {
  nlohmann::json j = scenarioToJson(testing::loadPaperCase("circle-1"));
  j["plant"] = nlohmann::json::parse(plant_json);
  return scenarioFromJson(j, registryWithTestEffects());
}

TEST(PlantModuleTest, ItsTermEntersTheRightHandSideAsTheEquationSays) {
  const Scenario s = withPlant(R"({"test_drag": {"linear_Nspm": 0.5, "angular_Nmsprad": 0.002}})");
  const Plant with(s.robot, s.plant, s.simulation.duration_s), without(s.robot);
  ASSERT_TRUE(with.hasForces());
  PlantState x;
  x << 0.3, -0.2, 0.7, 0.12, -0.8, 1.0;
  const WheelTorque tau(0.004, -0.003);
  const PlantState a = with.derivative(1.5, x, tau), b = without.derivative(1.5, x, tau);
  // M̄ = diag(m, I_c + m d²): the drag's accelerations −c_v v / m and −c_ω ω / I, the rest unchanged.
  EXPECT_NEAR(a[kV] - b[kV], -0.5 * 0.12 / s.robot.mass_kg, 1e-14);
  EXPECT_NEAR(a[kOmega] - b[kOmega], -0.002 * -0.8 / s.robot.inertia(), 1e-12);
  for (const int i : {kX, kY, kTheta, kDistance}) EXPECT_EQ(a[i], b[i]) << i;
}

TEST(PlantModuleTest, AWheelFrictionAsAModuleRunsAsTheBuiltInViscousFriction) {
  // The same physics two ways: the built-in friction (its own integration) and the module's term.
  const Scenario builtin = withPlant(R"({"friction": {"viscous_Nms": 2e-4, "coulomb_Nm": 0}})");
  const Scenario module = withPlant(R"({"test_viscous": {"viscous_Nms": 2e-4}})");
  const CaseRun a = runCase(builtin), b = runCase(module), ideal = runCase(testing::loadPaperCase("circle-1"));
  ASSERT_EQ(a.summary.status, RunStatus::Ok);
  ASSERT_EQ(b.summary.status, RunStatus::Ok);
  EXPECT_NEAR(b.summary.metrics.mse_x, a.summary.metrics.mse_x, 1e-10 * a.summary.metrics.mse_x);
  EXPECT_NEAR(b.summary.metrics.mse_theta, a.summary.metrics.mse_theta, 1e-10 * a.summary.metrics.mse_theta);
  EXPECT_NEAR(b.log.samples.back().x, a.log.samples.back().x, 1e-12);
  // And the friction acts: the MSE is not the ideal robot's.
  EXPECT_GT(std::abs(b.summary.metrics.mse_x - ideal.summary.metrics.mse_x), 1e-6 * ideal.summary.metrics.mse_x);
}

TEST(PlantModuleTest, TheFileTheParameterTableSetAndUncertaintyAndTheReportsTakeItWithNoOtherCode) {
  const Scenario s = withPlant(R"({"test_drag": {"linear_Nspm": 0.5}, "seed": 3})");
  ASSERT_EQ(s.plant.effects.size(), 1u);
  EXPECT_EQ(s.plant.effects[0].values, (std::vector<double>{0.5, 0.0}));  // a key left out takes its default
  // Written and read back: the same case.
  EXPECT_EQ(scenarioToJson(scenarioFromJson(scenarioToJson(s), registryWithTestEffects())), scenarioToJson(s));
  EXPECT_EQ(scenarioToJson(s)["plant"]["test_drag"], (nlohmann::json{{"angular_Nmsprad", 0.0}, {"linear_Nspm", 0.5}}));
  // Strict, and checked by the fields' rules, naming the key.
  EXPECT_EQ(testing::invalidArgumentMessage([] { withPlant(R"({"test_drag": {"linear": 1}})"); }),
            "plant.test_drag.linear: unknown key (expected one of angular_Nmsprad, linear_Nspm)");
  EXPECT_EQ(testing::invalidArgumentMessage([] { withPlant(R"({"test_drag": {"linear_Nspm": -1}})"); }),
            "plant.test_drag.linear_Nspm: expected a number >= 0, got -1");
  // A registry without it does not know it.
  nlohmann::json j = scenarioToJson(s);
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)scenarioFromJson(j); }).rfind("plant.test_drag: unknown key", 0), 0u);
  // Its numbers are the parameter table's: found, set, and named by --set and an uncertainty.
  const std::optional<ScenarioParameter> p = findParameter(s, "plant.test_drag.angular_Nmsprad");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->info.label, "test drag angular");
  EXPECT_EQ(p->info.unit, "N·m·s/rad");
  EXPECT_TRUE(p->info.sampled);
  const Scenario set =
      applyScenarioSettings(s, {parseScenarioSetting("plant.test_drag.angular_Nmsprad=0.01")}, registryWithTestEffects());
  EXPECT_EQ(set.plant.effect("test_drag")->values[1], 0.01);
  UncertaintySettings u;
  u.parameters.push_back({"plant.test_drag.linear_Nspm", {}});
  EXPECT_NO_THROW(checkUncertainKeys(s, u));
  EXPECT_FALSE(findParameter(testing::loadPaperCase("circle-1"), "plant.test_drag.linear_Nspm")) << "absent without it";
  // The reports' list and Plant line.
  EXPECT_EQ(plantEffectNames(s.plant), (std::vector<std::string>{"test drag"}));
  EXPECT_EQ(plantSettingsText(s.plant), "test drag linear 0.5 N·s/m, angular 0 N·m·s/rad; seed 3");
}

TEST(PlantModuleTest, ARegistryRefusesAModuleNamedAsABuiltInPartOrTwice) {
  Registry r = Registry::builtin();
  PlantEffectType friction = testing::dragEffectType();
  friction.name = "friction";
  EXPECT_THROW(r.add(friction), std::logic_error);
  PlantEffectType dashed = testing::dragEffectType();
  dashed.name = "test-drag";  // not a file key: --set plant.test-drag.… could not name it
  EXPECT_THROW(r.add(dashed), std::logic_error);
  // A realistic level the Realistic button could not switch on: one value short, or one its rule refuses.
  PlantEffectType short_level = testing::dragEffectType();
  short_level.realistic = {0.05};
  EXPECT_THROW(r.add(short_level), std::logic_error);
  PlantEffectType negative_level = testing::dragEffectType();
  negative_level.realistic = {0.05, -0.002};
  try {
    r.add(negative_level);
    ADD_FAILURE() << "a negative realistic drag was taken";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("plant.test_drag.angular_Nmsprad"), std::string::npos) << e.what();
  }
  EXPECT_EQ(r.findPlantEffect("test_drag"), nullptr);
  r.add(testing::dragEffectType());
  EXPECT_THROW(r.add(testing::dragEffectType()), std::logic_error);
  Scenario s = withPlant(R"({"test_drag": {}})");
  s.plant.effects.push_back(s.plant.effects.front());
  EXPECT_EQ(testing::invalidArgumentMessage([&] { s.validate(); }), "plant.test_drag: expected one of a kind, got two");
}

TEST(PlantModuleTest, APlantsLinesAreTheDrivesLimitThenEachModulesForThePlantsRobot) {
  Scenario s = withPlant(R"({"actuator": {"max_torque_Nm": 0.2}, "test_drag": {"linear_Nspm": 0.02, "angular_Nmsprad": 0.01}})");
  const std::vector<EffectLine> lines = s.plant.lines(s.robot);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], (EffectLine{EffectLine::Signal::WheelTorques, "drive limit ±τ_max", 0.2, true}));
  EXPECT_EQ(lines[1], (EffectLine{EffectLine::Signal::Speed, "test drag 0.01 N", 0.01 / 0.02, false}));
  EXPECT_EQ(lines[2], (EffectLine{EffectLine::Signal::YawRate, "test drag 1 mN·m", 1e-3 / 0.01, true}));
  // A module that draws nothing for its values, and the ideal plant: none.
  EXPECT_TRUE(withPlant(R"({"test_drag": {}})").plant.lines(s.robot).empty());
  EXPECT_TRUE(PlantSettings{}.lines(s.robot).empty());
}

}  // namespace
}  // namespace wmr
