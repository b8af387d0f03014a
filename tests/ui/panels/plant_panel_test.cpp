// The Plant dock's group of a module effect: made from the effect's field table alone, it shows a
// plant's values, sends the boxes' values, and is off with its numbers kept.

#include <gtest/gtest.h>

#include <cfloat>
#include <utility>
#include <vector>

#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QPushButton>

#include "common/random.hpp"
#include "panels/plant_panel.hpp"
#include "support/paper_cases.hpp"
#include "support/test_effects.hpp"

namespace wmr::ui {
namespace {

TEST(PlantPanelTest, AModuleEffectHasAGroupWithABoxPerFieldThatSetsItsNumbers) {
  PlantPanel panel(testing::registryWithTestEffects());
  PlantPanel bare(builtinRegistry());
  EXPECT_EQ(bare.effectGroup("test_drag"), nullptr);
  QGroupBox* drag = panel.effectGroup("test_drag");
  ASSERT_NE(drag, nullptr);
  EXPECT_EQ(drag->title(), "test drag");
  QDoubleSpinBox* linear = panel.box("test_drag.linear_Nspm");
  QDoubleSpinBox* angular = panel.box("test_drag.angular_Nmsprad");
  ASSERT_NE(linear, nullptr);
  ASSERT_NE(angular, nullptr);
  EXPECT_EQ(linear->suffix(), " N·s/m");

  const RobotParams nominal = testing::loadPaperCase("circle-1").robot;
  PlantSettings plant;
  plant.effects.push_back(EffectSpec::defaults(testing::registryWithTestEffects().findPlantEffect("test_drag")));
  plant.effects.back().values = {0.25, 0.125};
  panel.setPlant(plant, nominal);
  EXPECT_TRUE(drag->isChecked());
  EXPECT_FALSE(panel.effectGroup("test_viscous")->isChecked());
  EXPECT_EQ(linear->value(), 0.25);
  EXPECT_EQ(panel.plant(), plant);

  QString sent;
  QObject::connect(&panel, &PlantPanel::numberEdited, [&](const QString& key, double) { sent = key; });
  angular->setValue(0.5);
  EXPECT_EQ(sent, "plant.test_drag.angular_Nmsprad");
  ASSERT_EQ(panel.plant().effects.size(), 1u);
  EXPECT_EQ(panel.plant().effects[0].values, (std::vector<double>{0.25, 0.5}));
  // Off: no effect; on again: its numbers as they were.
  drag->setChecked(false);
  EXPECT_TRUE(panel.plant().effects.empty());
  drag->setChecked(true);
  ASSERT_EQ(panel.plant().effects.size(), 1u);
  EXPECT_EQ(panel.plant().effects[0].values, (std::vector<double>{0.25, 0.5}));
  // Realistic switches an effect with a realistic level on at it, and leaves one without as it is.
  panel.realisticButton()->click();
  EXPECT_TRUE(panel.plant().friction.has_value());
  ASSERT_EQ(panel.plant().effects.size(), 1u);
  EXPECT_EQ(panel.plant().effects[0].values, (std::vector<double>{0.05, 0.002}));
  EXPECT_EQ(linear->value(), 0.05);
  EXPECT_FALSE(panel.effectGroup("test_viscous")->isChecked());
  // The other effect switched on starts at its fields' defaults.
  panel.effectGroup("test_viscous")->setChecked(true);
  ASSERT_EQ(panel.plant().effects.size(), 2u);
  EXPECT_EQ(panel.plant().effects[1].name(), "test_viscous");
  EXPECT_EQ(panel.plant().effects[1].values, (std::vector<double>{0.0}));
}

TEST(PlantPanelTest, ABoxOfAGroupThatIsOnSendsItsTableKeyAndTheBoxesTakeTheTablesRanges) {
  PlantPanel panel(testing::registryWithTestEffects());
  const Scenario circle = testing::loadPaperCase("circle-1");
  PlantSettings plant;
  plant.friction = FrictionParams{0.001, 0.006, 1e-5};
  panel.setPlant(plant, circle.robot);
  std::vector<std::pair<QString, double>> sent;
  int whole = 0;
  QObject::connect(&panel, &PlantPanel::numberEdited, [&](const QString& key, double v) { sent.emplace_back(key, v); });
  QObject::connect(&panel, &PlantPanel::edited, [&] { ++whole; });

  // On: by its key. Off (the drive's group): the plant as a whole, which the box does not change.
  panel.box("friction.coulomb_Nm")->setValue(0.01);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0], std::make_pair(QString("plant.friction.coulomb_Nm"), 0.01));
  panel.box("actuator.max_torque_Nm")->setValue(0.5);
  EXPECT_EQ(whole, 1);
  EXPECT_FALSE(panel.plant().actuator);
  // A number whose 0 means none (a step, the no-load speed, the encoder) is the plant as a whole.
  panel.group(PlantPanel::kDisturbance)->setChecked(true);
  panel.group(PlantPanel::kSensing)->setChecked(true);
  whole = 0;
  panel.box("disturbance.force_N.step.value")->setValue(-0.2);  // a push forwards: negative values are typed too
  panel.box("sensing.encoder_counts_per_rev")->setValue(0.0);
  EXPECT_EQ(whole, 2);
  EXPECT_EQ(sent.size(), 1u);
  ASSERT_TRUE(panel.plant().disturbance && panel.plant().disturbance->force_N.step);
  EXPECT_EQ(panel.plant().disturbance->force_N.step->value, -0.2);
  EXPECT_FALSE(panel.plant().sensing->encoder_counts_per_rev);
  // A module effect's box, on: by its key.
  panel.effectGroup("test_drag")->setChecked(true);
  panel.box("test_drag.linear_Nspm")->setValue(0.3);
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[1].first, "plant.test_drag.linear_Nspm");

  // The ranges: the table's (with 0 for "none"), never a hand-set maximum.
  EXPECT_EQ(panel.box("disturbance.force_N.noise.bandwidth_hz")->maximum(), kMaxNoiseBandwidthHz);
  EXPECT_EQ(panel.box("disturbance.force_N.step.at_s")->maximum(), DBL_MAX);
  EXPECT_EQ(panel.box("disturbance.force_N.step.value")->minimum(), -DBL_MAX);
  QDoubleSpinBox* encoder = panel.box("sensing.encoder_counts_per_rev");
  EXPECT_EQ(encoder->minimum(), 0.0);
  EXPECT_EQ(encoder->maximum(), kMaxEncoderCounts);
  EXPECT_TRUE(encoder->toolTip().contains("a whole number 0 … 1e+09")) << encoder->toolTip().toStdString();
  EXPECT_EQ(panel.box("robot.mass_kg")->maximum(), DBL_MAX);
  EXPECT_EQ(panel.box("test_drag.linear_Nspm")->minimum(), 0.0);
}

TEST(PlantPanelTest, TheSeedIsAnyWholeNumberTheFileTakesAndTheOffModelErrorFollowsTheNominalRobot) {
  PlantPanel panel(builtinRegistry());
  const Scenario circle = testing::loadPaperCase("circle-1");
  PlantSettings plant;
  plant.friction = FrictionParams{0.001, 0.006, 1e-5};
  plant.seed = 3000000000u;  // beyond an int, as a file may hold
  panel.setPlant(plant, circle.robot);
  auto* seed = panel.findChild<QDoubleSpinBox*>("plant.seed");
  ASSERT_NE(seed, nullptr);
  EXPECT_EQ(seed->value(), 3e9);
  EXPECT_EQ(seed->maximum(), kMaxSeed);
  EXPECT_EQ(panel.plant().seed, 3000000000u);
  std::vector<std::pair<QString, double>> sent;
  QObject::connect(&panel, &PlantPanel::numberEdited, [&](const QString& key, double v) { sent.emplace_back(key, v); });
  seed->setValue(4e9);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0], std::make_pair(QString("plant.seed"), 4e9));
  // Realistic switches the effects on and keeps the case's seed.
  panel.realisticButton()->click();
  EXPECT_EQ(panel.plant().seed, 4000000000u);
  EXPECT_TRUE(panel.plant().robot.has_value());

  // The model error off: it shows the nominal robot as edited, and switched on starts from it.
  panel.setPlant(PlantSettings{}, circle.robot);
  RobotParams heavier = circle.robot;
  heavier.mass_kg = 0.7;
  panel.setNominal(heavier);
  EXPECT_EQ(panel.box("robot.mass_kg")->value(), 0.7);
  panel.group(PlantPanel::kModelError)->setChecked(true);
  ASSERT_TRUE(panel.plant().robot.has_value());
  EXPECT_EQ(panel.plant().robot->mass_kg, 0.7);
  // On, it is the plant's own robot: the nominal's edits leave it.
  heavier.mass_kg = 0.9;
  panel.setNominal(heavier);
  EXPECT_EQ(panel.plant().robot->mass_kg, 0.7);
}

}  // namespace
}  // namespace wmr::ui
