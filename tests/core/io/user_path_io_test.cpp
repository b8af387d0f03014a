// A user's path in scenario files, settings and CSV recordings (docs/model.md §13): round trips,
// the file beside the scenario, and every error naming the key or the row.

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/recorded_csv.hpp"
#include "io/report_io.hpp"
#include "io/scenario_io.hpp"
#include "support/paper_cases.hpp"

namespace wmr {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string errorOf(const json& j, const fs::path& base = {}) {
  return testing::invalidArgumentMessage([&] { (void)scenarioFromJson(j, builtinRegistry(), base); });
}

json withTrajectory(json trajectory) {
  json j = scenarioToJson(testing::loadPaperCase("circle-1"));
  j["trajectory"] = std::move(trajectory);
  j.erase("paper_mse");
  return j;
}

json corridorJson() {
  return {{"type", "waypoints"},
          {"speed_mps", 0.1},
          {"accel_mps2", 0.05},
          {"points", {{0, 0}, {0.5, 0}, {1, 0}, {1.35, 0.15}, {1.5, 0.5}, {1.5, 1}}}};
}

TEST(UserPathIoTest, WaypointsAndSamplesRoundTripExactly) {
  const Scenario a = scenarioFromJson(withTrajectory(corridorJson()));
  ASSERT_EQ(a.trajectory.points.size(), 6u);
  EXPECT_EQ(a.trajectory.points[3].x, 1.35);
  EXPECT_EQ(a.trajectory.points[3].y, 0.15);
  const json written = scenarioToJson(a);
  EXPECT_EQ(written["trajectory"], corridorJson());
  EXPECT_EQ(scenarioFromJson(written).trajectory, a.trajectory);
  json recorded = {{"type", "recorded"}, {"smoothing_s", 0.0}, {"samples", json::array()}};
  for (int k = 0; k < 8; ++k) recorded["samples"].push_back({0.5 * k + 0.1, 0.01 * k * k, 0.1 * k});
  const Scenario r = scenarioFromJson(withTrajectory(recorded));
  EXPECT_EQ(r.trajectory.points[7].t, 3.6);
  EXPECT_EQ(scenarioToJson(r)["trajectory"], recorded);
  // A changed point is a different trajectory (undo and sessions compare them).
  Scenario b = a;
  b.trajectory.points[2].y = 0.01;
  EXPECT_FALSE(b.trajectory == a.trajectory);
}

TEST(UserPathIoTest, AMalformedPointNamesItsIndexAndValue) {
  json t = corridorJson();
  t["points"][1] = {1};
  EXPECT_EQ(errorOf(withTrajectory(t)), "trajectory.points[1]: expected [x, y] (2 numbers), got an array [1]");
  t = corridorJson();
  t["points"][4] = {1, "a"};
  EXPECT_EQ(errorOf(withTrajectory(t)), "trajectory.points[4]: expected [x, y] (2 numbers), got an array [1,\"a\"]");
  t = corridorJson();
  t["points"] = "here";
  EXPECT_EQ(errorOf(withTrajectory(t)), "trajectory.points: expected an array of points [x, y], got \"here\"");
  t = corridorJson();
  t.erase("points");
  EXPECT_EQ(errorOf(withTrajectory(t)), "trajectory.points: expected the waypoints [[x, y], …], got none");
  t = corridorJson();
  t["file"] = "x.csv";  // only recorded paths read a file
  EXPECT_EQ(errorOf(withTrajectory(t)).rfind("trajectory.file: unknown key", 0), 0u) << errorOf(withTrajectory(t));
  EXPECT_EQ(errorOf(withTrajectory({{"type", "recorded"}, {"smoothing_s", 1.0}})),
            "trajectory.samples: expected the samples [[t, x, y], …] or a CSV file (trajectory.file), got none");
  EXPECT_EQ(errorOf(withTrajectory({{"type", "recorded"}, {"smoothing_s", 1.0}, {"file", "a.csv"}, {"samples", json::array()}})),
            "trajectory.file: expected either samples or a file, not both, got both");
}

class RecordedFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wmr_recorded_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "cases");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const fs::path& file, const std::string& text) const { std::ofstream(file) << text; }
  fs::path dir_;
};

TEST_F(RecordedFileTest, TheFileIsReadBesideTheScenarioAndWrittenBackAsSamples) {
  write(dir_ / "cases" / "run.csv", "# a logged run\nt,x,y,theta\n0,0,0,0\n1,0.1,0,0\n2,0.2,0.01,0.1\n3,0.3,0.03,0.2\n"
                                    "4,0.4,0.06,0.3\n5,0.5,0.1,0.4\n");
  json j = withTrajectory({{"type", "recorded"}, {"smoothing_s", 0.0}, {"file", "run.csv"}});
  std::ofstream(dir_ / "cases" / "s.json") << j.dump();
  const Scenario s = loadScenarioFile(dir_ / "cases" / "s.json");
  ASSERT_EQ(s.trajectory.points.size(), 6u);
  EXPECT_EQ(s.trajectory.points[5].t, 5.0);
  EXPECT_EQ(s.trajectory.points[5].y, 0.1);
  EXPECT_EQ(scenarioToJson(s)["trajectory"]["samples"].size(), 6u);  // a session holds the samples
  EXPECT_FALSE(scenarioToJson(s)["trajectory"].contains("file"));
  // Without the scenario's folder the file is not found, and the message says which.
  const std::string missing = errorOf(j, dir_);
  EXPECT_EQ(missing, "trajectory.file: run.csv: cannot open the recorded trajectory (" + (dir_ / "run.csv").string() +
                         ": No such file or directory)");
  // --set trajectory.file=… replaces the samples the scenario holds.
  const Scenario moved = applyScenarioSettings(s, {parseScenarioSetting("trajectory.file=" + (dir_ / "cases" / "run.csv").string())});
  EXPECT_EQ(moved.trajectory.points, s.trajectory.points);
}

TEST(RecordedCsvTest, EachBadRowIsNamedWithItsNumber) {
  const auto error = [](const std::string& text) {
    return testing::invalidArgumentMessage([&] { (void)parseRecordedCsv(text, "run.csv"); });
  };
  const std::string good = "0,0,0\n1,1,0\n2,2,0\n3,3,0\n4,4,0\n";
  EXPECT_EQ(error(good + "4,5,0\n"), "run.csv: row 6: t = 4 s repeats row 5's time");
  EXPECT_EQ(error(good + "3.5,5,0\n"), "run.csv: row 6: t = 3.5 s is before row 5's 4 s (the samples must be in time order)");
  EXPECT_EQ(error(good), "run.csv: expected at least 6 samples, got 5");
  EXPECT_EQ(error(good + "5,nan,0\n"), "run.csv: row 6: column x: expected a finite number, got 'nan'");
  EXPECT_EQ(error(good + "5,1e999,0\n"), "run.csv: row 6: column x: expected a number, got '1e999'");
  EXPECT_EQ(error(good + "5,a,0\n"), "run.csv: row 6: column x: expected a number, got 'a'");
  EXPECT_EQ(error(good + "5,1\n"), "run.csv: row 6: expected 3 values like the rows above, got 2");
  EXPECT_EQ(error("time,x\n" + good),
            "run.csv: row 1: expected a header naming the columns t, x and y (and theta), or a first sample, got 'time,x'");
  EXPECT_EQ(error("0,0\n"), "run.csv: row 1: expected 3 values (t, x, y) or 4 (t, x, y, theta), got 2");
  EXPECT_EQ(error(good + "5,+-1,0\n"), "run.csv: row 6: column x: expected a number, got '+-1'");
  EXPECT_EQ(error(good + "5,2e6,0\n"), "run.csv: row 6: column x: expected a number within ±1e6, got '2e6'");
  // Issue 28 item 5: a time beyond the bound is named by its row (it was "trajectory.samples[5].t"),
  // and a binary file's bytes are shown, not sent (a NUL cut the message before its closing quote).
  EXPECT_EQ(error(good + "5e300,5,0\n"), "run.csv: row 6: column t: expected a time within 1e6 s of the first row's 0 s, got '5e300'");
  EXPECT_EQ(error("0,0,0\n" + std::string("1000001,1,0\n")),
            "run.csv: row 2: column t: expected a time within 1e6 s of the first row's 0 s, got '1000001'");
  EXPECT_EQ(error(std::string("\x7f" "ELF\x02\x01\0\0\x1b[31m,x,y\n", 18) + good),
            "run.csv: row 1: expected a header naming the columns t, x and y (and theta), or a first sample, got "
            "'\\x7fELF\\x02\\x01\\x00\\x00\\x1b[31m,x,y'");
  EXPECT_EQ(error(good + "5,\xff\xfe\xc3\xa9,0\n"), "run.csv: row 6: column x: expected a number, got '\\xff\\xfeé'");
  EXPECT_EQ(error(good + std::string(100000, ',') + "\n"), "run.csv: row 6: expected at most 64 values, got more");
  EXPECT_EQ(parseRecordedCsv("\xEF\xBB\xBFt,x,y\n" + good + "5,5,0\n", "bom.csv").size(), 6u);  // Excel's byte order mark
  // Comments, blank lines, a header, CRLF line ends, a theta column and spaces are all fine.
  const std::vector<PathPoint> p = parseRecordedCsv("# run 3\r\n\r\nT_s, X_m, Y_m, theta\r\n0, 0, 0, 0\r\n1,1,0,0\r\n"
                                                    "2,2,0,0\n3,3,0,0\n4,4,0,0\n5,5,0.5,0.1\n",
                                                    "run.csv");
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[5].t, 5.0);
  EXPECT_EQ(p[5].y, 0.5);
}

TEST(RecordedCsvTest, ARunOfThisProgramIsARecordingByItsColumnNames) {
  Scenario s = testing::loadPaperCase("circle-1");
  RunLog log;
  ASSERT_EQ(testing::simulate(s, &log).status, RunStatus::Ok);
  const std::vector<PathPoint> p = parseRecordedCsv(runCsv(log), "circle-1.csv");
  ASSERT_EQ(p.size(), log.samples.size());
  EXPECT_EQ(p[100].t, log.samples[100].t);
  EXPECT_EQ(p[100].x, log.samples[100].x);  // the robot's path, not the reference's
  EXPECT_EQ(p[100].y, log.samples[100].y);
  EXPECT_EQ(testing::invalidArgumentMessage([] { (void)parseRecordedCsv("x,t,y\n0,0\n", "r.csv"); }),
            "r.csv: row 2: expected 3 values like the rows above, got 2");
  const std::vector<PathPoint> reordered = parseRecordedCsv("y_m,junk,T_s,x_m\n5,a,0,1\n6,b,1,2\n7,c,2,3\n8,d,3,4\n9,e,4,5\n10,f,5,6\n", "r.csv");
  EXPECT_EQ(reordered[2].t, 2.0);
  EXPECT_EQ(reordered[2].x, 3.0);
  EXPECT_EQ(reordered[2].y, 7.0);
}

TEST(RecordedCsvTest, TheShippedRecordingIsReadAndSmoothed) {
  const Scenario s = loadScenarioFile(fs::path(WMR_SOURCE_SCENARIO_DIR) / "recorded-infinity.json");
  EXPECT_EQ(s.trajectory.points.size(), 501u);
  EXPECT_EQ(s.trajectory.get("smoothing_s"), 1.0);
  const auto reference = s.trajectory.make();
  // The smoothed path stays within the noise (3 mm) plus the perturbation's 4 % of the lobe of
  // the paper's infinity.
  for (double t = 0.0; t <= 50.0; t += 0.5) {
    const ReferenceSample r = reference->at(t);
    EXPECT_NEAR(r.x, 0.75 + 0.75 * std::sin(2 * M_PI * t / 50), 0.04) << t;
    EXPECT_NEAR(r.y, 0.75 * std::sin(4 * M_PI * t / 50), 0.04) << t;
  }
}

}  // namespace
}  // namespace wmr
