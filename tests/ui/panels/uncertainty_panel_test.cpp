// The Uncertainty panel hands on the scenario's uncertainty exactly while its rows are untouched
// (a normal's mean has no column; a seed beyond the spin box's range), and reads edits.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QGroupBox>
#include <QSpinBox>
#include <QTableWidget>

#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "panels/uncertainty_panel.hpp"
#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

Scenario withUncertainty(const std::string& json) {
  nlohmann::json j = scenarioToJson(testing::loadPaperCase("circle-1"));
  j["uncertainty"] = parseJsonText(json);
  return scenarioFromJson(j);
}

TEST(UncertaintyPanelTest, AnUntouchedPanelHandsOnTheScenariosUncertaintyExactly) {
  const Scenario s = withUncertainty(R"({"samples": 5000, "seed": 4000000000, "sampling": "random", "parameters": [
      {"key": "initial.theta_rad", "normal": 0.02, "mean": 0.1, "lower": 0.05},
      {"key": "plant.robot.mass_kg", "uniform": [0.6, 0.7]},
      {"key": "robot.com_offset_m", "relative": 0.123456789012345}]})");
  UncertaintyPanel panel;
  panel.setScenario(s);
  ASSERT_TRUE(panel.uncertainty().has_value());
  EXPECT_EQ(*panel.uncertainty(), *s.uncertainty);
  // An edit is read from the table; the other rows stay as they were.
  panel.setRow(0, "initial.theta_rad", "normal", "0.03");
  const UncertaintySettings edited = *panel.uncertainty();
  EXPECT_EQ(edited.parameters[0].distribution.sigma, 0.03);
  EXPECT_FALSE(edited.parameters[0].distribution.mean.has_value());  // now centred on the nominal value
  EXPECT_EQ(edited.parameters[1], s.uncertainty->parameters[1]);
  EXPECT_EQ(edited.parameters[2], s.uncertainty->parameters[2]);
  EXPECT_EQ(edited.seed, 4000000000u);
  panel.samplesBox()->setValue(10);
  EXPECT_EQ(panel.uncertainty()->samples, 10u);
  // Bad values name the row; off is none.
  panel.setRow(1, "plant.robot.mass_kg", "uniform", "0.6 x");
  try {
    (void)panel.uncertainty();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("uncertainty row 2 (plant.robot.mass_kg)"), std::string::npos) << e.what();
  }
  panel.group()->setChecked(false);
  EXPECT_FALSE(panel.uncertainty().has_value());
}

}  // namespace
}  // namespace wmr::ui
