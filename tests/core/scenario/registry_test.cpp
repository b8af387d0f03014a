#include "scenario/registry.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "control/paper_pid.hpp"
#include "io/report_io.hpp"
#include "io/scenario_io.hpp"
#include "io/session_io.hpp"
#include "scenario/case_run.hpp"
#include "support/paper_cases.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {
namespace {

// A controller and a reference shape that exist only in this file: each is its class plus its
// registry entry, as a new built-in one would be. Nothing else in the program knows them.

/// Computed torque on half of u1: u2 = u1 / 2 (reads k1 … k4 only).
class HalfTorque final : public Controller {
 public:
  using Controller::Controller;
  std::string name() const override { return "test-half-torque"; }

 protected:
  WheelTorque torque(const BacksteppingOutput& law, const PlantState& plant, double, ControllerState&) const override {
    return torqueFor(plant, 0.5 * law.u1);
  }
};

ControllerType halfTorqueType() {
  return {"test-half-torque", "computed torque on u1 / 2 (test only)", parameterMask({"k1", "k2", "k3", "k4"}), false,
          [](const ControllerParams& p, const RobotDynamics& model) { return std::make_unique<HalfTorque>(p.gains, model); }};
}

/// Along +x from (x0, 0) at a constant speed.
class AlongX final : public Trajectory {
 public:
  AlongX(double x0, double speed) : x0_(x0), speed_(speed) {}
  std::string type() const override { return "test-along-x"; }
  ReferenceSample at(double t) const override {
    ReferenceSample s;
    s.x = x0_ + speed_ * t;
    s.v = speed_;
    return s;
  }

 private:
  double x0_, speed_;
};

TrajectoryType alongXType() {
  return {"test-along-x", "a line along +x (test only)",
          {{"start_x_m", "start x", "m", 0.0, ValueRule::Finite}, {"speed_mps", "speed", "m/s", 0.05, ValueRule::Positive}},
          [](std::span<const double> v, std::span<const PathPoint>) { return std::make_unique<AlongX>(v[0], v[1]); }};
}

Registry extended() {
  Registry r = Registry::builtin();
  r.add(halfTorqueType());  // the one registration line of each
  r.add(alongXType());
  return r;
}

nlohmann::json testScenarioJson() {
  nlohmann::json j = scenarioToJson(testing::loadPaperCase("line-1"));
  j["name"] = "test-case";
  j["trajectory"] = {{"type", "test-along-x"}, {"start_x_m", 0.5}, {"speed_mps", 0.1}};
  j["controller"]["name"] = "test-half-torque";
  j["simulation"]["duration_s"] = 10.0;
  return j;
}

TEST(RegistryTest, ATestOnlyControllerAndTrajectoryRunFromScenarioJsonThroughSimulationToTheReport) {
  const Registry registry = extended();
  const Scenario s = scenarioFromJson(testScenarioJson(), registry);
  EXPECT_EQ(s.controllerName(), "test-half-torque");
  EXPECT_EQ(s.trajectory.typeName(), "test-along-x");

  const CaseResult result(runCase(s));
  ASSERT_EQ(result.summary.status, RunStatus::Ok);
  ASSERT_EQ(result.log.samples.size(), 101u);  // N = 10 s / 0.1 s, samples k = 0 … N
  // The reference is the test shape's: x_r = 0.5 + 0.1 t, y_r = 0.
  EXPECT_DOUBLE_EQ(result.log.samples[50].x_r, 0.5 + 0.1 * 5.0);
  EXPECT_EQ(result.log.samples[50].y_r, 0.0);
  // The controller is the test one: at k = 0 (robot at rest at the origin, facing +x, reference
  // at rest heading 0 with v_r = 0.1) its torque is half the computed torque of u1.
  const RobotDynamics model(s.robot);
  const auto reference = s.trajectory.make();
  const BacksteppingOutput law = backstepping(s.gains, reference->at(0.0), 0.0, 0.0, 0.0, 0.0, 0.0);
  const WheelTorque expected = model.computedTorque(Eigen::Vector2d::Zero(), 0.5 * law.u1);
  EXPECT_DOUBLE_EQ(result.log.samples[0].tau_r, expected[0]);
  EXPECT_DOUBLE_EQ(result.log.samples[0].tau_l, expected[1]);
  EXPECT_NE(result.log.samples[0].tau_r, runCase(scenarioFromJson([] {
                                                   nlohmann::json j = testScenarioJson();
                                                   j["controller"]["name"] = "computed-torque";
                                                   return j;
                                                 }(), registry)).log.samples[0].tau_r);

  const nlohmann::json report = reportJson({result}, "test");
  EXPECT_EQ(report["cases"][0]["controller"], "test-half-torque");
  EXPECT_EQ(report["cases"][0]["trajectory"], "test-along-x");
  EXPECT_EQ(report["cases"][0]["status"], "ok");
  EXPECT_NE(reportMarkdown({result}, "test", {}).find("trajectory test-along-x, controller test-half-torque"),
            std::string::npos);
  // Written back, the scenario holds the test shape's own fields, and reads back the same.
  const nlohmann::json written = scenarioToJson(s);
  EXPECT_EQ(written["trajectory"], (nlohmann::json{{"type", "test-along-x"}, {"start_x_m", 0.5}, {"speed_mps", 0.1}}));
  EXPECT_EQ(scenarioToJson(scenarioFromJson(written, registry)), written);
}

TEST(RegistryTest, TuningSearchesOnlyWhatTheTestControllerReads) {
  const Scenario s = scenarioFromJson(testScenarioJson(), extended());
  PsoOptions pso;
  pso.particles = 6;
  pso.iterations = 2;
  const TuningRecord record = tuneGains({s}, testing::requestWith(pso));
  EXPECT_EQ(record.tuned, (std::vector<std::size_t>{3, 4, 5, 6}));  // k1 … k4, by its entry
}

TEST(RegistryTest, ASessionCarriesTheTestTypesWithItsRegistry) {
  const Registry registry = extended();
  Session session;
  session.scenario = scenarioFromJson(testScenarioJson(), registry);
  const Session back = sessionFromJson(sessionToJson(session), registry);
  EXPECT_EQ(back.scenario.controllerName(), "test-half-torque");
  // Without the registry that knows them, the names are refused with the built-in choices.
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)sessionFromJson(sessionToJson(session)); }),
            "scenario.trajectory.type: expected circle, infinity, line, waypoints, lap or recorded, got \"test-along-x\"");
}

TEST(RegistryTest, TheBuiltInRegistryKnowsTheShippedEntriesWithTheDefaultsFirst) {
  const Registry& r = builtinRegistry();
  ASSERT_EQ(r.controllers().size(), 5u);
  EXPECT_EQ(r.controllers().front()->name, "paper-pid");
  EXPECT_EQ(r.controllerNames(), "paper-pid, velocity-pid, computed-torque, kinematic, fopid");
  ASSERT_EQ(r.trajectories().size(), 6u);
  EXPECT_EQ(r.trajectories().front()->name, "circle");
  // Which parameters each reads: the dimensions tuning searches.
  const auto count = [](const ParameterMask& m) { return std::count(m.begin(), m.end(), true); };
  EXPECT_EQ(count(r.controller("paper-pid")->reads), 7);
  EXPECT_EQ(count(r.controller("fopid")->reads), 9);
  EXPECT_TRUE(r.controller("fopid")->fractional);
  EXPECT_FALSE(r.controller("paper-pid")->fractional);
  EXPECT_EQ(count(r.controller("velocity-pid")->reads), 6);
  EXPECT_EQ(count(r.controller("kinematic")->reads), 3);
}

TEST(RegistryTest, DuplicateOrIncompleteEntriesAreProgrammingErrors) {
  Registry r = Registry::builtin();
  EXPECT_THROW(r.add(paperPidType()), std::logic_error);
  ControllerType nameless = halfTorqueType();
  nameless.name.clear();
  EXPECT_THROW(r.add(nameless), std::logic_error);
  TrajectoryType no_factory = alongXType();
  no_factory.make = nullptr;
  EXPECT_THROW(r.add(no_factory), std::logic_error);
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)r.controller("pid", "--controller"); }),
            "--controller: expected one of paper-pid velocity-pid computed-torque kinematic fopid, got 'pid'");
}

TEST(ParameterTableTest, ASliderIsLogarithmicExactlyWhereItsRangeSpansTwoDecades) {
  for (const ParameterSpec& p : kParameters) {
    const bool two_decades = p.search_lower > 0.0 && p.search_upper / p.search_lower >= 100.0;
    EXPECT_EQ(p.slider == ScaleKind::Log, two_decades) << p.name;
    EXPECT_LE(p.search_lower, p.default_value) << p.name;  // the default lies in the search box
    EXPECT_LE(p.default_value, p.search_upper) << p.name;
  }
  // The table's defaults are the gains' defaults (docs/model.md §4).
  const Gains g;
  for (std::size_t i = 0; i < Gains::kCount; ++i) EXPECT_EQ(g[i], kParameters[i].default_value) << kParameters[i].name;
}

}  // namespace
}  // namespace wmr
