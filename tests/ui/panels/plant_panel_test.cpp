// The Plant dock's group of a module effect: made from the effect's field table alone, it shows a
// plant's values, sends the boxes' values, and is off with its numbers kept.

#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QPushButton>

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

  int edited = 0;
  QObject::connect(&panel, &PlantPanel::edited, [&] { ++edited; });
  angular->setValue(0.5);
  EXPECT_EQ(edited, 1);
  ASSERT_EQ(panel.plant().effects.size(), 1u);
  EXPECT_EQ(panel.plant().effects[0].values, (std::vector<double>{0.25, 0.5}));
  // Off: no effect; on again: its numbers as they were. Realistic leaves it as it is.
  drag->setChecked(false);
  EXPECT_TRUE(panel.plant().effects.empty());
  panel.realisticButton()->click();
  EXPECT_TRUE(panel.plant().friction.has_value());
  EXPECT_TRUE(panel.plant().effects.empty());
  drag->setChecked(true);
  ASSERT_EQ(panel.plant().effects.size(), 1u);
  EXPECT_EQ(panel.plant().effects[0].values, (std::vector<double>{0.25, 0.5}));
  // The other effect switched on starts at its fields' defaults.
  panel.effectGroup("test_viscous")->setChecked(true);
  ASSERT_EQ(panel.plant().effects.size(), 2u);
  EXPECT_EQ(panel.plant().effects[1].name(), "test_viscous");
  EXPECT_EQ(panel.plant().effects[1].values, (std::vector<double>{0.0}));
}

}  // namespace
}  // namespace wmr::ui
