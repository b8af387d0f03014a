#include "io/session_io.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "io/scenario_io.hpp"
#include "support/paper_cases.hpp"

namespace wmr {
namespace {

Session sample() {
  Session s;
  s.scenario = testing::loadPaperCase("line-1");
  s.scenario.gains.k1 = 0.123456789012345;
  s.baseline = testing::loadPaperCase("line-1");
  s.tuning.usePreset(PsoPreset::Constriction);
  s.tuning.pso.c2 = 1.5;  // edited after the preset
  s.tuning.pso.stall_iterations = 4;
  s.tuning.pso.particles = 12;
  s.tuning.pso.iterations = 7;
  s.tuning.seed = 99;
  s.tuning.pso.threads = 2;
  s.tuning.tuning.objective = "target";
  s.tuning.tuning.mask = {false, false, false, true, true, true, true, false, false};
  s.tuning.tuning.bounds.upper[4] = 42.5;
  s.tuning.joint_with = {"line-2", "circle-1"};
  s.cloud = {4, 6};
  return s;
}

TEST(SessionIoTest, RoundTripsEveryField) {
  const Session s = sample();
  const Session back = sessionFromJson(nlohmann::json::parse(sessionToJson(s).dump()));
  EXPECT_EQ(scenarioToJson(back.scenario), scenarioToJson(s.scenario));
  EXPECT_EQ(back.scenario.gains.k1, 0.123456789012345);  // to the last bit
  ASSERT_TRUE(back.baseline.has_value());
  EXPECT_EQ(scenarioToJson(*back.baseline), scenarioToJson(*s.baseline));
  EXPECT_TRUE(back.tuning == s.tuning);
  EXPECT_EQ(back.cloud, s.cloud);
  s.tuning.pso.validate(Bounds{{0.0}, {1.0}});
  EXPECT_EQ(back.tuning.pso.particles, 12u);
  EXPECT_EQ(back.tuning.pso.c1, PsoOptions::preset(PsoPreset::Constriction).c1);
  EXPECT_EQ(back.tuning.pso.constriction, 0.7298);
  EXPECT_EQ(back.tuning.pso.c2, 1.5);
  EXPECT_EQ(back.tuning.pso.stall_iterations, 4u);
  EXPECT_EQ(back.tuning.seed, 99u);
}

// The uncertainty (in the scenario) and a robust request (in "pso") come back as saved; a nominal
// request writes no robust keys, so sessions of before stay byte-identical (the test below).
TEST(SessionIoTest, RoundTripsTheUncertaintyAndARobustRequest) {
  Session s = sample();
  nlohmann::json j = scenarioToJson(s.scenario);
  j["uncertainty"] = nlohmann::json::parse(realisticUncertaintyJson());
  j["uncertainty"]["sampling"] = "lhs";
  s.scenario = scenarioFromJson(j);
  s.tuning.tuning.robust.mode = RobustMode::Cvar;
  s.tuning.tuning.robust.level = 0.75;
  s.tuning.tuning.robust.samples = 8;
  const nlohmann::json saved = sessionToJson(s);
  EXPECT_EQ(saved["pso"]["robust"], "cvar:0.75");
  EXPECT_EQ(saved["pso"]["samples"], 8);
  const Session back = sessionFromJson(nlohmann::json::parse(saved.dump()));
  ASSERT_TRUE(back.scenario.uncertainty.has_value());
  EXPECT_EQ(*back.scenario.uncertainty, *s.scenario.uncertainty);
  EXPECT_EQ(back.scenario.uncertainty->sampling, SamplingMethod::LatinHypercube);
  EXPECT_TRUE(back.tuning == s.tuning);
  EXPECT_EQ(sessionToJson(sample()).at("pso").count("robust"), 0u);
}

TEST(SessionIoTest, RoundTripsAnotherOptimiserItsOptionsAndAPolish) {
  Session s = sample();
  s.tuning.optimiser = "sade";
  s.tuning.optimiser_options = {{"members", 30}, {"variant", 7}};
  s.tuning.polish.method = "cobyla";
  s.tuning.polish.share = 0.15;
  s.tuning.polish.initial_step = 0.1;
  const nlohmann::json saved = sessionToJson(s);
  EXPECT_EQ(saved["pso"]["optimiser_options"]["variant"], 7);
  EXPECT_EQ(saved["pso"]["polish"], "cobyla");
  const Session back = sessionFromJson(nlohmann::json::parse(saved.dump()));
  EXPECT_TRUE(back.tuning == s.tuning);
  // The paper's PSO without a polish writes none of these keys.
  for (const char* key : {"optimiser_options", "polish", "polish_share", "polish_step"})
    EXPECT_EQ(sessionToJson(sample()).at("pso").count(key), 0u) << key;
  const auto message = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = saved;
    edit(j);
    return testing::invalidArgumentMessage([&] { (void)sessionFromJson(j); });
  };
  EXPECT_EQ(message([](auto& j) { j["pso"]["optimiser_options"]["F"] = 0.5; }), "pso.optimiser_options.F: unknown key (expected one of evaluations, members, variant)");
  EXPECT_EQ(message([](auto& j) { j["pso"]["optimiser_options"]["variant"] = 19; }),
            "pso.optimiser_options.variant: expected a whole number from 1 to 18, got 19");
  EXPECT_EQ(message([](auto& j) { j["pso"]["polish"] = "praxis"; }),
            "pso.polish: expected none, bobyqa, neldermead, sbplx or cobyla, got 'praxis'");
  EXPECT_EQ(message([](auto& j) { j["pso"]["polish_share"] = -0.1; }),
            "pso.polish_share: expected a fraction of the budget in [0, 1), got -0.1");
  EXPECT_EQ(message([](auto& j) { j["pso"]["optimiser"] = "nope"; }).substr(0, 34), "pso.optimiser: expected one of pso");
}

TEST(SessionIoTest, NoBaselineIsNull) {
  Session s = sample();
  s.baseline.reset();
  const nlohmann::json j = sessionToJson(s);
  EXPECT_TRUE(j["baseline"].is_null());
  EXPECT_FALSE(sessionFromJson(j).baseline.has_value());
}

TEST(SessionIoTest, ErrorsNameTheKeyPathAndTheValue) {
  const nlohmann::json good = sessionToJson(sample());
  const auto message = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return testing::invalidArgumentMessage([&] { (void)sessionFromJson(j); });
  };
  EXPECT_EQ(message([](auto&) {}), "(no exception)");
  EXPECT_NE(message([](auto& j) { j["format"] = "other"; }).find("format"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["version"] = 2; }).find("version"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j.erase("scenario"); }).find("scenario: missing"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["scenario"]["robot"]["mass_kg"] = -1; }).find("scenario.robot.mass_kg"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["baseline"]["controller"]["gains"]["k2"] = 0; }).find("baseline.controller.gains.k2"),
            std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["particles"] = 0; }).find("pso.particles"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["iterations"] = 2.5; }).find("pso.iterations"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["preset"] = "fast"; }).find("pso.preset"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["objective"] = "speed"; }).find("pso.objective"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["tune"] = {"k9"}; }).find("pso.tune[0]"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["bounds"]["k1"] = {5, 1}; }).find("k1"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["bounds"]["k1"] = "wide"; }).find("pso.bounds.k1"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["bounds"]["k7"] = {1, 2}; }).find("k7"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["joint_with"] = {"line-2", "line-2"}; }).find("pso.joint_with[1]"),
            std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["joint_with"] = {"nowhere"}; }).find("\"nowhere\""), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["cloud"] = {"k1"}; }).find("pso.cloud"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["speed"] = 1; }).find("pso.speed"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["c1"] = -1; }).find("pso.c1"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"]["constriction"] = 0; }).find("pso.constriction"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["pso"].erase("inertia_end"); }).find("pso.inertia_end: missing"), std::string::npos);
  EXPECT_NE(message([](auto& j) { j["extra"] = 1; }).find("extra"), std::string::npos);
}

// The session the window saves (sessionToJson, two-space indent) is byte-identical to the one
// recorded before the layered-core refactor; loading that file and saving it again gives it back.
// WMR_RECORD_GOLDEN=1 writes the file instead (only when the format is meant to change).
TEST(SessionIoTest, SavedSessionIsByteIdenticalToTheRecordedOne) {
  const std::string file = std::string(WMR_GOLDEN_DIR) + "/session.json";
  const std::string saved = sessionToJson(sample()).dump(2) + "\n";
  if (std::getenv("WMR_RECORD_GOLDEN") != nullptr) std::ofstream(file) << saved;
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << file;
  std::stringstream recorded;
  recorded << in.rdbuf();
  EXPECT_EQ(saved, recorded.str());
  EXPECT_EQ(sessionToJson(sessionFromJson(nlohmann::json::parse(recorded.str()))).dump(2) + "\n", recorded.str());
}

TEST(SessionIoTest, ASessionWithoutTheLaterOptimiserKeysStillOpens) {
  // Sessions saved before velocity_clamp, boundary and topology were written hold none: defaults.
  nlohmann::json j = sessionToJson(sample());
  for (const char* key : {"velocity_clamp", "boundary", "topology"}) j["pso"].erase(key);
  const Session back = sessionFromJson(j);
  EXPECT_EQ(back.tuning.pso.velocity_clamp, PsoOptions{}.velocity_clamp);
  EXPECT_EQ(back.tuning.pso.boundary, BoundaryRule::Clamp);
  j["pso"]["boundary"] = "bounce";
  EXPECT_EQ(testing::invalidArgumentMessage([&] { (void)sessionFromJson(j); }),
            "pso.boundary: expected clamp or reflect, got 'bounce'");
}

TEST(SessionIoTest, FileErrorsNameTheFile) {
  EXPECT_NE(testing::invalidArgumentMessage([] { (void)loadSessionFile("/nonexistent/s.json"); }).find("/nonexistent/s.json"),
            std::string::npos);
}

}  // namespace
}  // namespace wmr
