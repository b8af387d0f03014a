// Named gain sets: the library file and the session's "gain_sets" (issue 15).

#include "io/gain_sets.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/json_reader.hpp"
#include "io/session_io.hpp"
#include "support/paper_cases.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {
namespace {

using testing::invalidArgumentMessage;

GainLibrary twoSets() {
  GainSet a;
  a.name = "hand-tuned, circle-1";
  a.controller = "paper-pid";
  a.params.gains = {0.5, 0.1, 0.01, 0.6, 12.5, 7.25, 3.0};
  a.note = "k1 raised until MSE x fell";
  GainSet b;
  b.name = "fopid try";
  b.controller = "fopid";
  b.params.gains = {1.0, 0.0, 0.0, 0.3, 5.0, 5.0, 5.0};
  b.params.fractional.lambda = 0.7;
  b.params.fractional.mu = 1.2000000000000002;  // kept to the last bit
  return {a, b};
}

std::string errorOf(const nlohmann::json& sets) {
  return invalidArgumentMessage([&] { gainSetsFromJson(sets, "sets"); });
}

TEST(GainSetsTest, ALibraryReadsBackToTheLastBit) {
  const GainLibrary sets = twoSets();
  const nlohmann::json j = gainSetsToJson(sets);
  EXPECT_EQ(gainSetsFromJson(j, "sets"), sets);
  EXPECT_FALSE(j[0].contains("fractional"));  // orders of 1 are not written
  EXPECT_EQ(j[1]["fractional"]["mu"].get<double>(), 1.2000000000000002);
  EXPECT_FALSE(j[1].contains("note"));
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "wmr_gain_sets_test.json";
  {
    std::ofstream out(file);
    out << gainLibraryText(sets);
  }
  EXPECT_EQ(loadGainLibraryFile(file), sets);
  std::filesystem::remove(file);
}

TEST(GainSetsTest, EveryErrorNamesItsKeyPath) {
  nlohmann::json good = gainSetsToJson(twoSets());
  EXPECT_EQ(errorOf(nlohmann::json::object()), "sets: expected an array of gain sets, got an object {}");
  nlohmann::json j = good;
  j[1]["gains"]["k1"] = 0;
  EXPECT_EQ(errorOf(j).rfind("sets[1].gains.k1: ", 0), 0u) << errorOf(j);
  j = good;
  j[0]["gains"].erase("k4");
  EXPECT_EQ(errorOf(j).rfind("sets[0].gains.k4: ", 0), 0u) << errorOf(j);
  j = good;
  j[1]["name"] = j[0]["name"];
  EXPECT_EQ(errorOf(j), "sets[1].name: expected a name no other set has, got \"hand-tuned, circle-1\" again");
  j = good;
  j[0]["controller"] = "pid-of-my-own";
  EXPECT_EQ(errorOf(j).rfind("sets[0].controller: ", 0), 0u) << errorOf(j);
  j = good;
  j[0]["colour"] = "red";
  EXPECT_EQ(errorOf(j).rfind("sets[0].colour: ", 0), 0u) << errorOf(j);
  j = good;
  j[0]["name"] = std::string(kMaxGainSetName + 1, 'x');
  EXPECT_EQ(errorOf(j), "sets[0].name: expected a name of at most 200 characters, got 201 characters");
  j = good;
  j[1]["fractional"]["lambda"] = 2.5;
  EXPECT_EQ(errorOf(j).rfind("sets[1].fractional.lambda: ", 0), 0u) << errorOf(j);
  j = good;
  j[0]["name"] = "";
  EXPECT_EQ(errorOf(j).rfind("sets[0].name: ", 0), 0u) << errorOf(j);
}

TEST(GainSetsTest, ALibraryFileNamesItselfInItsErrors) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "wmr_gain_sets_bad.json";
  {
    std::ofstream out(file);
    out << R"({"format": "wmr-tuner-session", "version": 1, "sets": []})";
  }
  EXPECT_EQ(invalidArgumentMessage([&] { loadGainLibraryFile(file); }),
            file.string() + ": format: expected \"wmr-tuner gain sets\", got \"wmr-tuner-session\"");
  std::filesystem::remove(file);
}

TEST(GainSetsTest, TheShippedLibraryHoldsTheTunedSetsTheReadmeReports) {
  const GainLibrary sets = loadGainLibraryFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/../gain-sets/paper-itae-seed1.json");
  ASSERT_EQ(sets.size(), testing::kPaperCaseNames.size());
  // circle-1's set is what the paper preset (seed 1, itae) tunes: `wmr-tuner --headless --tune`.
  const Scenario s = testing::loadPaperCase("circle-1");
  const TuningRecord tuned = tuneGains({s}, TuningRequest{});
  EXPECT_EQ(sets[0].name, "circle-1, paper preset, itae, seed 1");
  EXPECT_EQ(sets[0].controller, "paper-pid");
  EXPECT_EQ(sets[0].params.gains, tuned.best.gains);
}

TEST(GainSetsTest, ASessionCarriesItsGainSetsAndOneWithoutStaysAsItWas) {
  Session session;
  session.scenario = testing::loadPaperCase("circle-1");
  EXPECT_FALSE(sessionToJson(session).contains("gain_sets"));
  session.gain_sets = twoSets();
  const nlohmann::json j = sessionToJson(session);
  ASSERT_TRUE(j.contains("gain_sets"));
  EXPECT_EQ(sessionFromJson(j).gain_sets, session.gain_sets);
  nlohmann::json bad = j;
  bad["gain_sets"][0]["gains"]["Kp"] = -1;
  EXPECT_EQ(invalidArgumentMessage([&] { sessionFromJson(bad); }).rfind("gain_sets[0].gains.Kp: ", 0), 0u);
}

}  // namespace
}  // namespace wmr
