// The Scenario dock's number boxes are the parameter table's numbers: each takes its number's
// range (no hand-set maximum cuts a value a file holds), and an edit sends its key and the value
// as typed, and nothing else of the case.

#include <gtest/gtest.h>

#include <cfloat>
#include <utility>
#include <vector>

#include <QDoubleSpinBox>

#include "panels/number_box.hpp"
#include "panels/scenario_panel.hpp"
#include "scenario/registry.hpp"
#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

TEST(ScenarioPanelTest, EachBoxIsATableNumberWithItsRangeAndSendsItsKeyAndTheValueAsTyped) {
  ScenarioPanel panel({"circle-1", "line-1"}, builtinRegistry());
  Scenario circle = testing::loadPaperCase("circle-1");
  // Beyond the maxima the boxes had by hand (a duration of 1e5 s, a mass of 1e4 kg): shown as held.
  circle.simulation.duration_s = 2e5;
  circle.simulation.sample_period_s = 0.1;
  circle.robot.mass_kg = 2.5e4;
  panel.setScenario(circle, "circle-1");
  EXPECT_EQ(panel.durationBox()->value(), 2e5);
  EXPECT_EQ(panel.massBox()->value(), 2.5e4);

  // Every number of the panel by its key, with the table's range: mass > 0 (0 typed is kept for
  // the run to refuse), a start anywhere, the reference's radius a number of a circle.
  ASSERT_EQ(panel.box("robot.mass_kg"), panel.massBox());
  EXPECT_EQ(panel.massBox()->minimum(), 0.0);
  EXPECT_EQ(panel.massBox()->maximum(), DBL_MAX);
  EXPECT_EQ(panel.box("initial.x_m")->minimum(), -DBL_MAX);
  QDoubleSpinBox* radius = panel.box("trajectory.radius_m");
  ASSERT_NE(radius, nullptr);
  EXPECT_EQ(radius->value(), circle.trajectory.get("radius_m"));
  EXPECT_TRUE(panel.massBox()->toolTip().contains("robot.mass_kg: a number > 0"));
  EXPECT_EQ(panel.box("trajectory.slope"), nullptr);

  std::vector<std::pair<QString, double>> sent;
  int edited = 0;
  QObject::connect(&panel, &ScenarioPanel::numberEdited, [&](const QString& key, double v) { sent.emplace_back(key, v); });
  QObject::connect(&panel, &ScenarioPanel::edited, [&] { ++edited; });
  panel.massBox()->setValue(0.0);
  radius->setValue(1.25);
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0], std::make_pair(QString("robot.mass_kg"), 0.0));
  EXPECT_EQ(sent[1], std::make_pair(QString("trajectory.radius_m"), 1.25));
  EXPECT_EQ(edited, 0) << "a number is sent by its key, not as the whole panel";

  // A refusal names the table's range, not the box's bounds.
  auto* mass = static_cast<NumberBox*>(panel.massBox());
  QString typed = "-2 kg";  // beyond the box: Qt hands it to fixup() when the edit ends
  mass->fixup(typed);
  Q_EMIT mass->editingFinished();
  EXPECT_TRUE(mass->refusal().startsWith("'-2' refused: expected a number > 0 kg")) << mass->refusal().toStdString();
  EXPECT_EQ(mass->value(), 0.0);
  // The case shown again with the value the box keeps (an undo of another edit): still marked, and
  // the tooltip still says why.
  Scenario as_held = circle;
  as_held.robot.mass_kg = 0.0;
  panel.setScenario(as_held, "circle-1");
  EXPECT_TRUE(mass->toolTip().startsWith("'-2' refused")) << mass->toolTip().toStdString();
  EXPECT_TRUE(mass->toolTip().contains("robot.mass_kg: a number > 0")) << mass->toolTip().toStdString();

  // Another reference type: its own boxes, by its own keys; the circle's are gone.
  panel.setScenario(testing::loadPaperCase("line-1"), "line-1");
  EXPECT_EQ(panel.box("trajectory.radius_m"), nullptr);
  EXPECT_EQ(panel.referenceCount(), testing::loadPaperCase("line-1").trajectory.type->fields.size());
  for (std::size_t i = 0; i < panel.referenceCount(); ++i)
    EXPECT_EQ(panel.box(QString::fromStdString("trajectory." + testing::loadPaperCase("line-1").trajectory.type->fields[i].key)),
              panel.referenceBox(i));
}

}  // namespace
}  // namespace wmr::ui
