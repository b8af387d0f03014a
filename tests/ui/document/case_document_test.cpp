// The case document without a window: typed edits change the one edited scenario, each is one
// undo step told by its key, an undo restores the state to the last bit, and what does not fit
// the case is refused with the state unchanged.

#include "document/case_document.hpp"

#include <QUndoStack>
#include <gtest/gtest.h>

#include "common/value_check.hpp"
#include "io/scenario_io.hpp"
#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

/// Counts the document's signals.
struct Signals {
  int changed = 0, restored = 0;
  explicit Signals(CaseDocument& doc) {
    QObject::connect(&doc, &CaseDocument::changed, [this] { ++changed; });
    QObject::connect(&doc, &CaseDocument::restored, [this] { ++restored; });
  }
};

std::string fileText(const Scenario& s) { return scenarioToJson(s).dump(); }

UncertaintySettings massUncertainty(const std::string& key) {
  UncertaintySettings u;
  UncertainParameter p;
  p.key = key;
  p.distribution.fraction = 0.2;
  u.parameters.push_back(p);
  return u;
}

TEST(CaseDocumentTest, EachTypedEditIsOneUndoStepToldByItsKeyAndUndoRestoresTheStateExactly) {
  CaseDocument doc;
  Signals seen(doc);
  const Scenario circle = testing::loadPaperCase("circle-1");
  doc.load(circle, "circle-1");
  EXPECT_EQ(doc.title(), "circle-1");
  EXPECT_EQ(doc.undoStack()->count(), 0);

  ControllerParams p = circle.params();
  p.gains.k1 = 0.1 + 0.2;  // not a short decimal: the undo must bring back the bits, not a rounding
  doc.setTunable(p);
  doc.setParameter("robot.mass_kg", 0.7);
  doc.setParameter("plant.robot.inertia_c_kgm2", 0.02);
  ASSERT_EQ(doc.undoStack()->count(), 3);
  EXPECT_EQ(doc.undoStack()->text(0).toStdString(), "k1 0.3 → 0.3");
  EXPECT_EQ(doc.undoStack()->text(1).toStdString(), "robot.mass_kg 0.65 → 0.7");
  EXPECT_EQ(doc.undoStack()->text(2).toStdString(), "plant.robot.inertia_c_kgm2 3.6e-05 → 0.02");
  EXPECT_EQ(seen.changed, 3);
  EXPECT_EQ(doc.scenario().gains.k1, 0.1 + 0.2);
  EXPECT_EQ(doc.scenario().robot.mass_kg, 0.7);
  ASSERT_TRUE(doc.scenario().plant.robot);
  EXPECT_EQ(doc.scenario().plant.robot->inertia_c_kgm2, 0.02);
  // The plant's own robot is a copy of the nominal one as it was edited, with the key changed.
  EXPECT_EQ(doc.scenario().plant.robot->mass_kg, 0.7);
  EXPECT_EQ(doc.loaded().robot.mass_kg, circle.robot.mass_kg);  // what Reset goes back to stays

  const std::string after = fileText(doc.scenario());
  EXPECT_TRUE(doc.undo());
  EXPECT_TRUE(doc.undo());
  EXPECT_EQ(seen.restored, 2);
  EXPECT_EQ(seen.changed, 3) << "an undo is not an edit";
  EXPECT_EQ(doc.scenario().gains.k1, 0.1 + 0.2);
  EXPECT_EQ(doc.scenario().robot.mass_kg, circle.robot.mass_kg);
  EXPECT_FALSE(doc.scenario().plant.robot);
  EXPECT_TRUE(doc.undo());
  EXPECT_EQ(fileText(doc.scenario()), fileText(circle));
  EXPECT_FALSE(doc.undo());
  EXPECT_TRUE(doc.redo());
  EXPECT_TRUE(doc.redo());
  EXPECT_TRUE(doc.redo());
  EXPECT_FALSE(doc.redo());
  EXPECT_EQ(fileText(doc.scenario()), after);

  // Loading starts a new history at the loaded case.
  doc.load(testing::loadPaperCase("line-1"), "");
  EXPECT_EQ(doc.undoStack()->count(), 0);
  EXPECT_EQ(doc.title(), "file: line-1");
  EXPECT_EQ(fileText(doc.scenario()), fileText(doc.loaded()));
}

TEST(CaseDocumentTest, ASliderDragOnOneGainIsOneStepAndANamedActionIsNeverMerged) {
  CaseDocument doc;
  const Scenario circle = testing::loadPaperCase("circle-1");
  doc.load(circle, "circle-1");
  ControllerParams p = circle.params();
  for (const double k1 : {0.31, 0.32, 0.33, 0.34}) {
    p.gains.k1 = k1;
    doc.setTunable(p);  // within kMergeMs of each other
  }
  ASSERT_EQ(doc.undoStack()->count(), 1);
  EXPECT_EQ(doc.undoStack()->text(0).toStdString(), "k1 0.3 → 0.34");
  doc.setTunable(circle.params(), "Reset gains");
  doc.setTunable(circle.params(), "Reset gains");  // nothing changed: no step
  ASSERT_EQ(doc.undoStack()->count(), 2);
  EXPECT_EQ(doc.undoStack()->text(1).toStdString(), "Reset gains: k1 0.34 → 0.3");
}

TEST(CaseDocumentTest, AChangeOfManySettingsIsToldByThePartsItSwitchesOnOrOff) {
  CaseDocument doc;
  const Scenario circle = testing::loadPaperCase("circle-1");
  doc.load(circle, "circle-1");
  PlantSettings plant;
  plant.friction = FrictionParams{1e-4, 2e-3, 1e-5};
  plant.actuator = ActuatorLimits{0.2, 33.0};
  doc.setPlant(plant, "Realistic");
  doc.setPlant({}, "Ideal");  // named: never merged with the one before
  ControllerParams p = circle.params();
  p.gains.k1 = 0.5;
  p.gains.k2 = 6.0;
  p.fractional.mu = 0.9;
  doc.setTunable(p, "Apply best gains");
  ASSERT_EQ(doc.undoStack()->count(), 3);
  EXPECT_EQ(doc.undoStack()->text(0).toStdString(), "Realistic: 6 settings: plant.actuator on, plant.friction on, plant.seed on");
  EXPECT_EQ(doc.undoStack()->text(1).toStdString(), "Ideal: 6 settings: plant.actuator off, plant.friction off, plant.seed off");
  EXPECT_EQ(doc.undoStack()->text(2).toStdString(), "Apply best gains: 3 settings: k1, k2, controller.fractional.mu");
  p.fractional.mu = 0.8;
  doc.setTunable(p);
  EXPECT_EQ(doc.undoStack()->text(3).toStdString(), "controller.fractional.mu 0.9 → 0.8");
}

TEST(CaseDocumentTest, GainsPutOnACaseKeepItsFopidMemoryAndAGainSetBringsItsController) {
  CaseDocument doc;
  Scenario s = testing::loadPaperCase("circle-1");
  s.controller = builtinRegistry().controller("fopid");
  s.fractional.memory = 400;
  doc.load(s, "");
  ControllerParams p = s.params();
  p.fractional.mu = 0.8;
  p.fractional.memory = 50;  // another case's: never a tunable parameter
  doc.setTunable(p);
  EXPECT_EQ(doc.scenario().fractional.mu, 0.8);
  EXPECT_EQ(doc.scenario().fractional.memory, 400u);

  p.gains.Kp = 2.0;
  doc.setControllerAndGains(builtinRegistry().controller("paper-pid"), p, "Apply gain set 'quick'");
  EXPECT_EQ(doc.scenario().controllerName(), "paper-pid");
  EXPECT_EQ(doc.scenario().gains.Kp, 2.0);
  ASSERT_EQ(doc.undoStack()->count(), 2);
  EXPECT_EQ(doc.undoStack()->text(1).toStdString(), "Apply gain set 'quick': 2 settings: Kp, controller.name");
  doc.undo();
  EXPECT_EQ(doc.scenario().controllerName(), "fopid");  // one step: controller and gains together
  EXPECT_EQ(doc.scenario().gains.Kp, s.gains.Kp);
}

TEST(CaseDocumentTest, WhatDoesNotFitTheCaseIsRefusedNamingItAndNothingChanges) {
  CaseDocument doc;
  Signals seen(doc);
  const Scenario line = testing::loadPaperCase("line-1");
  doc.load(line, "line-1");
  // An uncertainty on a number a line does not have, or one that is not valid.
  EXPECT_EQ(testing::invalidArgumentMessage([&] { doc.setUncertainty(massUncertainty("trajectory.radius_m")); }).rfind(
                "uncertainty.parameters.trajectory.radius_m", 0),
            0u);
  UncertaintySettings none = massUncertainty("robot.mass_kg");
  none.samples = 0;
  EXPECT_NE(testing::invalidArgumentMessage([&] { doc.setUncertainty(none); }), "(no exception)");
  // A number the case lacks, and a value outside a number's range.
  EXPECT_EQ(testing::invalidArgumentMessage([&] { doc.setParameter("trajectory.radius_m", 1.0); }),
            "trajectory.radius_m: no such number in this case");
  EXPECT_EQ(testing::invalidArgumentMessage([&] { doc.setParameter("robot.mass_kg", -1.0); }),
            "robot.mass_kg: -1 is not a number > 0");
  EXPECT_EQ(testing::invalidArgumentMessage([&] { doc.setParameter("robot.mass", 1.0); }),
            "robot.mass: no such number in this case");
  EXPECT_EQ(seen.changed, 0);
  EXPECT_EQ(doc.undoStack()->count(), 0);
  EXPECT_EQ(fileText(doc.scenario()), fileText(line));

  // One that fits is taken, and is one step.
  doc.setUncertainty(massUncertainty("robot.mass_kg"));
  ASSERT_TRUE(doc.scenario().uncertainty);
  EXPECT_EQ(doc.scenario().uncertainty->parameters.front().key, "robot.mass_kg");
  EXPECT_EQ(doc.undoStack()->count(), 1);
  // A value out of range typed into a box is the case as typed (the run refuses it, naming it).
  doc.edit([](Scenario& s) { s.simulation.duration_s = -3.0; });
  EXPECT_EQ(doc.scenario().simulation.duration_s, -3.0);
  EXPECT_EQ(doc.undoStack()->count(), 2);
}

TEST(CaseDocumentTest, ABoxNumberIsTakenAsTypedByItsKeyToldByTheTableAndAKeyTheCaseLacksChangesNothing) {
  CaseDocument doc;
  Signals seen(doc);
  const Scenario line = testing::loadPaperCase("line-1");
  doc.load(line, "line-1");
  // Out of its range, as a box holds it: taken, and the run's check names the key.
  EXPECT_TRUE(doc.setNumber("robot.mass_kg", 0.0));
  EXPECT_EQ(doc.scenario().robot.mass_kg, 0.0);
  EXPECT_EQ(testing::invalidArgumentMessage([&] { doc.scenario().validate(); }).rfind("robot.mass_kg", 0), 0u);
  EXPECT_TRUE(doc.setNumber("simulation.duration_s", 2e5));  // no box maximum cuts a number the file takes
  EXPECT_EQ(doc.scenario().simulation.duration_s, 2e5);
  ASSERT_EQ(doc.undoStack()->count(), 2);
  EXPECT_EQ(doc.undoStack()->text(0).toStdString(), "robot.mass_kg 0.65 → 0");
  EXPECT_EQ(doc.undoStack()->text(1).toStdString(), "simulation.duration_s " + formatSignificant(line.simulation.duration_s) +
                                                         " → 2e+05");
  // A number the case lacks (the ideal plant has no friction; a line has no radius): nothing.
  EXPECT_FALSE(doc.setNumber("plant.friction.coulomb_Nm", 0.01));
  EXPECT_FALSE(doc.setNumber("trajectory.radius_m", 1.0));
  EXPECT_EQ(seen.changed, 2);
  EXPECT_EQ(doc.undoStack()->count(), 2);
  EXPECT_FALSE(doc.scenario().plant.friction);
  // The same value again is no step.
  EXPECT_TRUE(doc.setNumber("simulation.duration_s", 2e5));
  EXPECT_EQ(doc.undoStack()->count(), 2);
  EXPECT_TRUE(doc.undo());
  EXPECT_EQ(doc.scenario().simulation.duration_s, line.simulation.duration_s);
}

TEST(CaseDocumentTest, APathDragRunsEachMoveIsOneStepWhenFinishedAndAPathNoSplineFollowsGoesBack) {
  CaseDocument doc;
  Signals seen(doc);
  const Scenario corridor = testing::loadPaperCase("corridor");
  ASSERT_EQ(corridor.trajectory.typeName(), "waypoints");
  doc.load(corridor, "");
  std::vector<PathPoint> points = corridor.trajectory.points;
  points[3].y += 0.05;
  EXPECT_EQ(doc.setPoints(points, "move waypoint 4", false), nullptr);
  points[3].y += 0.05;
  EXPECT_EQ(doc.setPoints(points, "move waypoint 4", false), nullptr);
  EXPECT_EQ(seen.changed, 2) << "each move of a drag runs";
  EXPECT_EQ(doc.undoStack()->count(), 0) << "the history waits for the end of the drag";
  EXPECT_NE(doc.setPoints(points, "move waypoint 4", true), nullptr);
  ASSERT_EQ(doc.undoStack()->count(), 1);
  EXPECT_EQ(doc.undoStack()->text(0).toStdString(), "move waypoint 4");
  EXPECT_EQ(doc.scenario().trajectory.points[3].y, corridor.trajectory.points[3].y + 0.05 + 0.05);

  // A waypoint dropped on the one before it: no spline follows the path.
  const std::vector<PathPoint> kept = doc.scenario().trajectory.points;
  std::vector<PathPoint> reversed = kept;
  reversed[2] = reversed[1];  // a waypoint on its neighbour
  doc.setPoints(reversed, "move waypoint 3", false);
  EXPECT_NE(testing::invalidArgumentMessage([&] { doc.setPoints(reversed, "move waypoint 3", true); }), "(no exception)");
  EXPECT_EQ(doc.undoStack()->count(), 1);
  ASSERT_EQ(doc.scenario().trajectory.points.size(), kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(doc.scenario().trajectory.points[i].x, kept[i].x);
    EXPECT_EQ(doc.scenario().trajectory.points[i].y, kept[i].y);
  }
  doc.undo();
  EXPECT_EQ(fileText(doc.scenario()), fileText(corridor));
}

}  // namespace
}  // namespace wmr::ui
