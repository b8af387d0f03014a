// End-to-end tests of the wmr-tuner executable: exit codes, the one-line errors, and the files.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/scenario_io.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id too: two trees' suites run at once on one machine (a clone's CI beside a
    // developer's ctest) must not share, and remove, each other's folders.
    dir_ = fs::temp_directory_path() / ("wmr_cli_test_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// platform empty: QT_QPA_PLATFORM, DISPLAY and WAYLAND_DISPLAY unset (a machine with no display).
  Result run(const std::string& args, const std::string& prefix = "", const std::string& platform = "offscreen") const {
    // The window keeps its layout and recent files in QSettings: a folder of the test's own.
    const std::string config = " XDG_CONFIG_HOME='" + (dir_ / "config").string() + "'";
    const std::string env = platform.empty() ? " env -u QT_QPA_PLATFORM -u DISPLAY -u WAYLAND_DISPLAY" + config + " '"
                                             : " env QT_QPA_PLATFORM=" + platform + config + " '";
    const std::string cmd = prefix + env + WMR_TUNER_BINARY + "' " + args + " >'" +
                            (dir_ / "stdout").string() + "' 2>'" + (dir_ / "stderr").string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(dir_ / "stdout");
    r.err = slurp(dir_ / "stderr");
    return r;
  }
  /// Each ARGS, added to a headless run of circle-1, is refused: exit 2, one line on stderr that
  /// holds EXPECTED, and no report written.
  void expectRefused(const std::vector<std::pair<std::string, std::string>>& cases) const {
    const fs::path out = dir_ / "out";
    for (const auto& [args, expected] : cases) {
      const Result r = run("--headless --no-figures --scenario circle-1 " + args + " --out '" + out.string() + "'");
      EXPECT_EQ(r.code, 2) << args;
      EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
      EXPECT_NE(r.err.find(expected), std::string::npos) << args << ": " << r.err;
      EXPECT_FALSE(fs::exists(out / "report.json")) << args;
    }
  }
  fs::path dir_;
};

TEST_F(CliTest, UnknownFlagIsExitTwoWithOneLine) {
  const Result r = run("--headless --frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST_F(CliTest, MalformedValuesNameTheFlagAndValue) {
  struct Case {
    const char* args;
    const char* expected;
  };
  for (const Case& c : {Case{"--headless --gains Kp=abc", "wmr-tuner: --gains Kp: expected a decimal number such as 0.5, -3 or 5e-5, got 'abc'\n"},
                        Case{"--headless --gains Kq=1", "wmr-tuner: --gains: expected a gain name among Kp Ki Kd k1 k2 k3 k4 lambda mu, got 'Kq'\n"},
                        Case{"--headless --duration -3", "wmr-tuner: --duration: expected a number > 0, got '-3'\n"},
                        Case{"--headless --integrator euler", "wmr-tuner: --integrator: expected rk4 or rk45, got 'euler'\n"},
                        Case{"--headless --gains k2=0 --scenario circle-1",
                             "wmr-tuner: circle-1: controller.gains.k2: expected a number > 0, got 0\n"},
                        Case{"--headless --step 0.5 --scenario line-1",
                             "wmr-tuner: line-1: simulation.step_s: expected a number <= sample_period_s (0.1), got 0.5\n"}}) {
    const Result r = run(std::string(c.args) + " --out '" + (dir_ / "o").string() + "'");
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_EQ(r.err, c.expected) << c.args;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << c.args << ": nothing is written on bad input";
  }
  const Result nan = run("--headless --gains Kp=nan");
  EXPECT_EQ(nan.code, 2);
  EXPECT_EQ(lines(nan.err), 1u);
}

TEST_F(CliTest, UnknownScenarioListsTheKnownOnes) {
  const Result r = run("--headless --scenario circle-9");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u);
  EXPECT_NE(r.err.find("circle-1, circle-2"), std::string::npos) << r.err;
}

TEST_F(CliTest, MalformedScenarioFileIsOneLineNamingTheFileAndKey) {
  nlohmann::json j = nlohmann::json::parse(slurp(fs::path(WMR_SOURCE_SCENARIO_DIR) / "circle-1.json"));
  j["trajectory"]["period_s"] = -3;
  const fs::path file = dir_ / "bad.json";
  std::ofstream(file) << j.dump();
  const Result r = run("--headless --scenario '" + file.string() + "' --out '" + (dir_ / "o").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "wmr-tuner: " + file.string() + ": trajectory.period_s: expected a number > 0, got -3\n");
}

TEST_F(CliTest, PaperRunWritesTheReportAndOneCsvPerCase) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --scenario paper --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  ASSERT_EQ(report["cases"].size(), 6u);
  for (const auto& c : report["cases"]) {
    const std::string name = c["name"];
    EXPECT_EQ(c["status"], "ok") << name;
    EXPECT_GT(c["mse"]["x"].get<double>(), 0.0);
    EXPECT_GT(c["paper_mse"]["theta"].get<double>(), 0.0);
    EXPECT_EQ(c["controller"], "paper-pid");
    for (const char* key : {"Kp", "Ki", "Kd", "k1", "k2", "k3", "k4"}) EXPECT_TRUE(c["gains"][key].is_number());
    const std::string csv = slurp(out / (name + ".csv"));
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "t,x,y,theta,x_r,y_r,theta_r,e1,e2,e3,v,omega,v_c,omega_c,tau_r,tau_l,lyapunov");
    EXPECT_EQ(lines(csv), c["samples"].get<std::size_t>() + 1);
    // The table on stdout has the case and its status.
    EXPECT_NE(r.out.find(name), std::string::npos);
  }
  EXPECT_NE(r.out.find("MSE theta"), std::string::npos);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "temporary file left: " << e.path();
}

TEST_F(CliTest, OverridesReachTheReport) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --scenario circle-2 --controller computed-torque --gains k1=0.4,k4=3 "
                       "--duration 10 --sample-period 0.05 --step 0.02 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json c = nlohmann::json::parse(slurp(out / "report.json"))["cases"][0];
  EXPECT_EQ(c["controller"], "computed-torque");
  EXPECT_EQ(c["gains"]["k1"].get<double>(), 0.4);
  EXPECT_EQ(c["gains"]["k4"].get<double>(), 3.0);
  EXPECT_EQ(c["gains"]["k2"].get<double>(), 5.0);  // not given: the scenario's
  EXPECT_EQ(c["duration_s"].get<double>(), 10.0);
  EXPECT_EQ(c["samples"].get<int>(), 201);           // 10 / 0.05 + 1
  EXPECT_DOUBLE_EQ(c["step_s"].get<double>(), 0.0166666666666666667);  // largest T0/n ≤ 0.02
}

// --set reaches every case, before the dedicated flags; the report carries the scenario as run,
// and that scenario re-runs to the same numbers.
TEST_F(CliTest, SetChangesAnyScenarioKeyAndTheReportHoldsTheScenarioAsRun) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --no-figures --scenario circle-1 --scenario line-1 --set initial.x_m=0.5 "
                       "--set simulation.integrator=rk45 --set controller.gains.k1=0.2 --gains k1=0.4 "
                       "--out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  ASSERT_EQ(report["cases"].size(), 2u);
  for (const nlohmann::json& c : report["cases"]) {
    EXPECT_EQ(c["scenario"]["initial"]["x_m"].get<double>(), 0.5) << c["name"];
    EXPECT_EQ(c["integrator"], "rk45");
    EXPECT_EQ(c["gains"]["k1"].get<double>(), 0.4) << "the dedicated flag comes after --set";
    EXPECT_EQ(c["scenario"]["controller"]["gains"]["k1"].get<double>(), 0.4);
  }
  // The first case's scenario, saved as a file, gives the same numbers.
  { std::ofstream(dir_ / "again.json") << report["cases"][0]["scenario"].dump(2); }
  const fs::path again = dir_ / "again";
  const Result r2 = run("--headless --no-figures --scenario '" + (dir_ / "again.json").string() + "' --out '" + again.string() + "'");
  ASSERT_EQ(r2.code, 0) << r2.err;
  const nlohmann::json c2 = nlohmann::json::parse(slurp(again / "report.json"))["cases"][0];
  EXPECT_EQ(c2["mse"], report["cases"][0]["mse"]);
  EXPECT_EQ(c2["itae"], report["cases"][0]["itae"]);
}

// Issue 28 item 6: a report.json is a scenario source, every case with the gains it reports
// (`--scenario out/report.json` failed with "name: missing"). Tuned gains on the realistic plant
// and a user path, so that the gains, the plant's seed and the points all have to come back.
TEST_F(CliTest, AReportReRunsEveryCaseToTheSameNumbers) {
  const fs::path first = dir_ / "first", again = dir_ / "again";
  const Result r = run("--headless --no-figures --scenario circle-2 --scenario oval-lap --plant realistic --duration 4 "
                       "--tune --particles 5 --iterations 3 --out '" + first.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const Result r2 = run("--headless --no-figures --scenario '" + (first / "report.json").string() + "' --out '" +
                        again.string() + "'");
  ASSERT_EQ(r2.code, 0) << r2.err;
  const nlohmann::json a = nlohmann::json::parse(slurp(first / "report.json"));
  const nlohmann::json b = nlohmann::json::parse(slurp(again / "report.json"));
  ASSERT_EQ(a["cases"].size(), 2u);
  ASSERT_EQ(b["cases"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const nlohmann::json &x = a["cases"][i], &y = b["cases"][i];
    EXPECT_TRUE(x.contains("tuning")) << "the first run tuned";
    EXPECT_FALSE(y.contains("tuning")) << "the re-run only simulates";
    EXPECT_NE(x["gains"], x["tuning"]["start_gains"]) << "tuned gains, not the scenario's";
    EXPECT_EQ(x["tuning"]["start_gains"].size(), 7u);
    for (const char* key : {"name", "gains", "mse", "itae", "iae", "ise", "peak", "status", "saturation_fraction", "scenario"})
      EXPECT_EQ(x[key], y[key]) << x["name"] << " " << key;
    const std::string csv = x["name"].get<std::string>() + ".csv";
    EXPECT_EQ(slurp(first / csv), slurp(again / csv)) << csv;
  }
  // Refused in one line: a study's file, and a report whose two copies of the gains disagree.
  nlohmann::json edited = a;
  edited["cases"][1]["gains"]["k1"] = 0.123;
  { std::ofstream(dir_ / "edited.json") << edited.dump(); }
  { std::ofstream(dir_ / "mc.json") << R"({"program": "wmr-tuner", "kind": "monte-carlo", "cases": []})"; }
  nlohmann::json broken = a;
  broken["cases"][0]["scenario"]["robot"]["mass_kg"] = -1;
  { std::ofstream(dir_ / "broken.json") << broken.dump(); }
  for (const auto& [file, expected] : std::vector<std::pair<std::string, std::string>>{
           {"edited.json", "edited.json: cases[1].gains: expected the gains of cases[1].scenario.controller.gains ("},
           {"mc.json", "mc.json: kind: expected a scenario or a report.json (whose cases re-run; a monte-carlo file's "
                       "cases are in the report.json beside it), got 'monte-carlo'"},
           {"broken.json", "broken.json: cases[0].scenario.robot.mass_kg: expected a number > 0, got -1"}}) {
    const Result bad = run("--headless --no-figures --scenario '" + (dir_ / file).string() + "' --out '" +
                           (dir_ / "bad").string() + "'");
    EXPECT_EQ(bad.code, 2) << file;
    EXPECT_EQ(lines(bad.err), 1u) << bad.err;
    EXPECT_NE(bad.err.find(expected), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << file;
  }
}

// --plant realistic puts the compiled-in share/plants/realistic.json under every case; the reports
// then name the effects, carry the saturation score and the CSVs the measured and commanded columns.
TEST_F(CliTest, PlantRealisticReachesEveryCaseAndTheReportsSayWhatItDid) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --no-figures --scenario line-2 --scenario circle-1 --plant realistic "
                       "--set plant.actuator.max_torque_Nm=0.001 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("saturated"), std::string::npos) << r.out;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  const nlohmann::json realistic = nlohmann::json::parse(slurp(fs::path(WMR_SOURCE_SCENARIO_DIR) / ".." / "plants" / "realistic.json"));
  for (const nlohmann::json& c : report["cases"]) {
    EXPECT_EQ(c["plant_effects"], nlohmann::json({"model error", "friction", "disturbance", "actuator limits", "sensing"}));
    EXPECT_GT(c["saturation_fraction"].get<double>(), 0.0) << c["name"];
    EXPECT_LE(c["saturation_fraction"].get<double>(), 1.0) << c["name"];
    EXPECT_EQ(c["scenario"]["plant"]["actuator"]["max_torque_Nm"].get<double>(), 0.001) << "--set after --plant";
    EXPECT_EQ(c["scenario"]["plant"]["friction"]["coulomb_Nm"], realistic["friction"]["coulomb_Nm"]);
    EXPECT_EQ(c["scenario"]["plant"]["sensing"]["delay_s"], realistic["sensing"]["delay_s"]);
  }
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("Plant: model error"), std::string::npos);
  EXPECT_NE(md.find("In saturation"), std::string::npos);
  const std::string summary = slurp(out / "report.csv");
  EXPECT_NE(summary.find("plant_effects,saturation_fraction,version"), std::string::npos);
  const std::string csv = slurp(out / "line-2.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,x,y,theta,x_r,y_r,theta_r,e1,e2,e3,v,omega,v_c,omega_c,tau_r,tau_l,lyapunov,"
            "x_meas,y_meas,theta_meas,v_meas,omega_meas,tau_r_cmd,tau_l_cmd");
  // The scenario as run re-runs to the same numbers (noise and all: the seed is in it).
  { std::ofstream(dir_ / "again.json") << report["cases"][0]["scenario"].dump(2); }
  const fs::path again = dir_ / "again";
  const Result r2 = run("--headless --no-figures --scenario '" + (dir_ / "again.json").string() + "' --out '" + again.string() + "'");
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(again / "report.json"))["cases"][0]["mse"], report["cases"][0]["mse"]);
  // Without effects, no extra column or key.
  const Result ideal = run("--headless --no-figures --scenario circle-1 --plant ideal --out '" + again.string() + "'");
  ASSERT_EQ(ideal.code, 0) << ideal.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(again / "report.json"))["cases"][0].count("plant_effects"), 0u);
}

// --monte-carlo N: each case's gains on N sampled robots; the reports' numbers are the per-sample
// CSV's, and the same command gives the same files.
TEST_F(CliTest, MonteCarloWritesItsReportsCsvAndFiguresAndIsDeterministic) {
  const fs::path out = dir_ / "out";
  const std::string args = "--headless --scenario circle-1 --uncertainty realistic --uncertain "
                           "plant.robot.mass_kg=uniform:0.3:1.2 --uncertain initial.theta_rad=normal:0.05:-0.1: "
                           "--uncertain initial.x_m=normal:0.01::2.51 "
                           "--sampling lhs --monte-carlo 40 --size 400x300 --dpi 60 --out '";
  const Result r = run(args + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("monte carlo"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("monte-carlo.json, monte-carlo.md, 2 CSV files and 11 figures"), std::string::npos) << r.out;
  for (const char* f : {"circle-1-mc-trajectory.png", "circle-1-mc-position-error.png", "circle-1-mc-orientation-error.png",
                        "circle-1-mc-distribution.png", "monte-carlo.md"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const nlohmann::json mc = nlohmann::json::parse(slurp(out / "monte-carlo.json"));
  const nlohmann::json& c = mc["cases"][0];
  EXPECT_EQ(c["samples"], 40);
  EXPECT_EQ(c["uncertainty"]["sampling"], "lhs");
  ASSERT_EQ(c["uncertainty"]["parameters"].size(), 3u) << "--uncertain replaces the list";
  EXPECT_EQ(c["uncertainty"]["parameters"][1].count("upper"), 0u) << "an empty HI: no upper bound";
  EXPECT_EQ(c["uncertainty"]["parameters"][2].count("lower"), 0u) << "an empty LO: no lower bound";
  // The CSV holds every sample; the p95 in the report is the one of its column.
  const std::string csv = slurp(out / "circle-1-mc.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "sample,plant.robot.mass_kg,initial.theta_rad,initial.x_m,status,diverged_at_s,mse_x,mse_y,mse_theta,itae,"
            "saturation");
  EXPECT_EQ(lines(csv), 41u);
  std::vector<double> theta;
  std::istringstream rows(csv);
  std::string row;
  std::getline(rows, row);
  while (std::getline(rows, row)) {
    std::vector<std::string> cells;
    std::stringstream cs(row);
    for (std::string cell; std::getline(cs, cell, ',');) cells.push_back(cell);
    const double mass = std::stod(cells[1]), angle = std::stod(cells[2]), x = std::stod(cells[3]);
    EXPECT_GE(mass, 0.3);
    EXPECT_LE(mass, 1.2);
    EXPECT_GE(angle, -0.1);
    EXPECT_LE(x, 2.51);
    if (cells[4] == "ok") theta.push_back(std::stod(cells[8]));
  }
  ASSERT_FALSE(theta.empty());
  std::sort(theta.begin(), theta.end());
  const double h = 0.95 * static_cast<double>(theta.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(h);
  const double p95 = theta[lo] + (h - static_cast<double>(lo)) * (theta[std::min(lo + 1, theta.size() - 1)] - theta[lo]);
  EXPECT_NEAR(c["scores"]["mse_theta"]["p95"].get<double>(), p95, 1e-12 * p95);
  EXPECT_EQ(c["diverged"].get<std::size_t>() + theta.size(), 40u);
  // The same command, the same numbers (at another thread count too).
  const fs::path again = dir_ / "again";
  ASSERT_EQ(run(args + again.string() + "' --no-figures").code, 0);
  EXPECT_EQ(slurp(again / "circle-1-mc.csv"), csv);
}

TEST_F(CliTest, RobustTuningComparesBothGainSetsOnAFreshPopulation) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --no-figures --scenario circle-1 --uncertainty realistic --tune --particles 6 "
                       "--iterations 3 --robust cvar:0.5 --samples 4 --validation-samples 30 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("tuning against 4 sampled robots (cvar:0.5)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("robust.json, robust.md"), std::string::npos) << r.out;
  const nlohmann::json robust = nlohmann::json::parse(slurp(out / "robust.json"));
  const nlohmann::json& c = robust["cases"][0];
  EXPECT_EQ(c["nominal_tuned"]["samples"], 30);
  EXPECT_EQ(c["robust_tuned"]["samples"], 30);
  EXPECT_EQ(c["robust_tuned"]["uncertainty"]["seed"], 2) << "a fresh population: another seed than the tuning's";
  EXPECT_EQ(c["robust_tuned"]["tuning"]["robust"], "cvar:0.5");
  EXPECT_EQ(c["robust_tuned"]["tuning"]["robust_samples"], 4);
  EXPECT_EQ(c["nominal_tuned"]["tuning"].count("robust"), 0u);
  // The report's case is the robust-tuned one.
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["cases"][0]["gains"], c["robust_tuned"]["gains"]);
  EXPECT_NE(slurp(out / "robust.md").find("| fresh population: p95 MSE θ |"), std::string::npos);
}

TEST_F(CliTest, BadUncertaintyIsOneLineNamingTheFlagOrTheKey) {
  expectRefused({
           {"--monte-carlo 10", "--monte-carlo: the case circle-1 has no uncertainty to sample"},
           {"--monte-carlo 0", "--monte-carlo: expected"},
           {"--uncertain robot.mass_kg=relative", "--uncertain: expected KEY=relative:F"},
           {"--uncertain robot.mass_kg=uniform:1:x", "--uncertain robot.mass_kg=uniform:1:x: expected numbers"},
           {"--uncertain robot.mas_kg=relative:0.1 --monte-carlo 3", "uncertainty.parameters.robot.mas_kg: expected a number this scenario sets"},
           {"--uncertain plant.friction.coulomb_Nm=relative:0.1 --monte-carlo 3",
            "expected a number this scenario sets (it has no plant: add it first, with --plant or --set plant.KEY=VALUE)"},
           // Issue 28 item 5: each of these suggested plant.friction.
           {"--uncertain trajectory.points=relative:0.1 --monte-carlo 3",
            "(trajectory has no points; the numbers of trajectory: center_x_m, center_y_m, period_s, radius_m)"},
           {"--plant realistic --uncertain plant.frictio.x=relative:0.1 --monte-carlo 3",
            "(a plant has no frictio; its parts: robot, friction, disturbance, actuator, sensing)"},
           {"--plant realistic --uncertain plant.friction.x=relative:0.1 --monte-carlo 3",
            "(plant.friction has no x; the numbers of plant.friction: coulomb_Nm, smoothing_radps, viscous_Nms)"},
           {"--uncertain robot.mass_kg.x=relative:0.1 --monte-carlo 3", "(robot.mass_kg is a number, with nothing inside it)"},
           {"--uncertain trajectory.type.x=relative:0.1 --monte-carlo 3", "(trajectory.type is not an object)"},
           {"--uncertain robot=relative:0.1 --monte-carlo 3", "(robot is an object; the numbers of robot: com_offset_m, "},
           {"--uncertain robot.mass_kg=normal:2 --monte-carlo 50", "circle-1: uncertainty sample"},
           {"--uncertainty nosuch", "--uncertainty: expected realistic, none or a JSON file holding an uncertainty object"},
           {"--sampling halton", "--sampling: expected sobol, lhs or random, got 'halton'"},
           {"--robust mean", "--robust: expected --tune with it"},
           {"--tune --robust median", "--robust: expected nominal, mean, worst or cvar:LEVEL"},
           {"--tune --robust mean --samples 5", "--robust: the case circle-1 has no uncertainty"},
           {"--tune --samples 5", "--samples: expected --robust with it"},
           {"--uncertainty realistic --set uncertainty.samples=0 --monte-carlo 3", "uncertainty.samples: expected a whole number 1"}});
  // A path's points are a list, and the message says so (it suggested plant.friction).
  const Result r = run("--headless --no-figures --scenario corridor --uncertain trajectory.points=relative:0.1 --monte-carlo 3 "
                       "--out '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "wmr-tuner: corridor: --uncertain trajectory.points=relative:0.1: uncertainty.parameters.trajectory.points: "
                   "expected a number this scenario sets (trajectory.points is a list, not sampled; the numbers of "
                   "trajectory: accel_mps2, speed_mps), got 'trajectory.points'\n");
}

// Issue 28 item 4: what was accepted in silence, each now one line (they failed on the main of
// 1e5e082: 0x10 became 16 kg, +1e-400 became 0, the repeats kept their last value, --uncertain was
// ignored and --threads was refused with a Monte Carlo).
TEST_F(CliTest, NothingIsAcceptedInSilence) {
  expectRefused({
      {"--set robot.mass_kg=0x10", "--set robot.mass_kg: expected a decimal number such as 0.5, -3 or 5e-5, got '0x10'"},
      {"--gains Kp=+1e-400", "--gains Kp: expected 0 or a number of magnitude >= 4.9e-324 (smaller ones read as 0), got '+1e-400'"},
      {"--gains Kp=1e400", "--gains Kp: expected a number of magnitude <= 1.8e308"},
      {"--set robot.mass_kg=1e-400", "--set robot.mass_kg: expected 0 or a number of magnitude >= 4.9e-324"},
      {"--gains k1=0x1p3", "--gains k1: expected a decimal number"},
      {"--gains k1=inf", "--gains k1: expected a decimal number"},
      {"--duration 1e-400", "--duration: expected 0 or a number of magnitude"},
      {"--bounds k1=0x1:2 --tune", "--bounds k1 LOW: expected a decimal number"},
      {"--tune --tune-gains k1,k1", "--tune-gains: expected each gain at most once, got 'k1' twice"},
      {"--tune --optimizer cmaes --optimizer-option members=12 --optimizer-option members=14",
       "--optimizer-option members: expected each option once, got it twice (12 and 14)"},
      {"--duration 10 --duration 20", "--duration: expected it once (it is not repeatable), got '10' and '20'"},
      {"--tune --tune", "--tune: expected it once (it is not repeatable), got it 2 times"},
      {"--uncertain plant.robot.mass_kg=relative:0.2", "--uncertain: expected --monte-carlo or --robust with it"},
      {"--uncertainty realistic", "--uncertainty: expected --monte-carlo or --robust with it"},
      {"--threads 2", "--threads: expected --tune or --monte-carlo with it, got neither"},
  });
  // --threads sets the Monte Carlo's threads, and the result does not depend on them.
  const std::string mc = "--headless --no-figures --scenario circle-1 --uncertainty realistic --monte-carlo 40 ";
  ASSERT_EQ(run(mc + "--threads 1 --out '" + (dir_ / "a").string() + "'").code, 0);
  const Result r = run(mc + "--threads 2 --out '" + (dir_ / "b").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "a" / "circle-1-mc.csv"), slurp(dir_ / "b" / "circle-1-mc.csv"));
  // A number JSON does not spell is still taken as typed, and an integer stays one.
  EXPECT_EQ(run("--headless --no-figures --scenario circle-1 --set robot.mass_kg=+.65 --set simulation.duration_s=5 "
                "--out '" + (dir_ / "c").string() + "'").code, 0);
}

// Issue 28 item 5: messages that name the flag the user typed, the system's reason, and a
// file name of reasonable length (each failed on 1e5e082).
TEST_F(CliTest, MessagesNameTheFlagTheReasonAndAShortenedName) {
  const std::string long_name = (dir_ / std::string(3000, 'n')).string() + ".json";
  expectRefused({
      {"--scenario '" + (dir_ / "missing.json").string() + "'", "missing.json: cannot open the scenario file (No such file or directory)"},
  });
  const Result r = run("--headless --no-figures --scenario '" + long_name + "' --out '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_LT(r.err.size(), 400u) << "a long name is shortened";
  EXPECT_NE(r.err.find("…"), std::string::npos) << r.err.substr(0, 300);
}

TEST_F(CliTest, BadOptimiserChoicesAreOneLineNamingTheFlag) {
  expectRefused({
           {"--optimizer cmaes", "--optimizer: expected --tune with it"},
           {"--tune --optimizer cma-es", "--optimizer: expected one of pso, cmaes, de, sade or pagmo-pso, got 'cma-es'"},
           {"--tune --optimizer-option sigma0=0.3", "--optimizer-option: expected --optimizer other than pso with it"},
           {"--tune --optimizer cmaes --optimizer-option sigma=0.3", "--optimizer-option: expected one of members, evaluations or sigma0, got 'sigma'"},
           {"--tune --optimizer cmaes --optimizer-option sigma0=nan", "--optimizer-option sigma0: expected a decimal number such as 0.5, -3 or 5e-5, got 'nan'"},
           {"--tune --optimizer cmaes --optimizer-option sigma0=2", "--optimizer-option sigma0: expected a number from 1e-06 to 1, got 2"},
           {"--tune --optimizer de --optimizer-option members=3", "--optimizer-option members: expected a whole number from 7 to 100000, got 3"},
           {"--tune --optimizer cmaes --optimizer-option sigma0", "--optimizer-option: expected KEY=VALUE"},
           {"--tune --optimizer cmaes --particles 20", "--particles: expected --optimizer pso with it (a PSO setting)"},
           {"--tune --polish praxis", "--polish: expected none, bobyqa, neldermead, sbplx or cobyla, got 'praxis'"},
           {"--tune --polish-share 0.3", "--polish-share: expected --polish with it"},
           {"--tune --polish bobyqa --polish-share 1", "--polish-share: expected a fraction of the budget in [0, 1), got 1"},
           {"--tune --polish bobyqa --polish-step 0", "--polish-step: expected a number > 0"},
           {"--tune --polish bobyqa --polish-step 0.5", "--polish-step: expected a fraction of each range in (0, 0.5), got 0.5"},
           {"--tune --optimizer cmaes --optimizer-option evaluations=4", "--optimizer-option evaluations: expected at least the members (10), got 4"},
           {"--tune --optimizer de --optimizer-option F=1.5", "--optimizer-option F: expected a number from 0 to 1, got 1.5"},
           {"--tune --optimizer pagmo-pso --optimizer-option members=10 --optimizer-option neighb_param=22",
            "--optimizer-option neighb_param: expected fewer than the members (10), got 22"},
           {"--tune --velocity-clamp -1", "--velocity-clamp: expected a number >= 0"}});
}

TEST_F(CliTest, AnotherOptimiserWithAPolishIsInTheReportAndItsRequestReadsBack) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --no-figures --scenario circle-1 --tune --optimizer de --optimizer-option members=10 "
                       "--optimizer-option evaluations=100 --polish neldermead --polish-share 0.3 --threads 2 --out '" +
                       out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(out / "report.json"));
  const nlohmann::json& t = report["cases"][0]["tuning"];
  EXPECT_EQ(t["optimiser"], "de");
  EXPECT_EQ(t["options"]["members"], 10);
  EXPECT_EQ(t["options"]["evaluations"], 100);
  EXPECT_EQ(t["options"]["F"], 0.8);  // the defaults are written out
  EXPECT_EQ(t["polish"], "neldermead");
  EXPECT_EQ(t["polish_share"], 0.3);
  EXPECT_EQ(t["evaluations"], 100);  // 70 of DE (7 generations of 10), 30 polished
  EXPECT_EQ(t["iterations_done"], 7 + 3);
  std::ifstream md(out / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("de, 10 members × 7 generations, F = 0.8, CR = 0.9, variant = 2, then neldermead on the last 30 "
                      "simulations (30 % of 100)"),
            std::string::npos)
      << text;
}

TEST_F(CliTest, CompareTunesEveryControllerWithTheChosenOptimiserAndBudget) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --no-figures --scenario circle-1 --compare paper-pid,computed-torque --tune "
                       "--optimizer cmaes --optimizer-option evaluations=40 --polish bobyqa --polish-share 0.25 --out '" +
                       out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json cmp = nlohmann::json::parse(slurp(out / "compare.json"));
  for (const auto& run : cmp["cases"][0]["runs"]) {
    EXPECT_EQ(run["tuning"]["optimiser"], "cmaes");
    EXPECT_EQ(run["tuning"]["polish"], "bobyqa");
    EXPECT_EQ(run["tuning"]["evaluations"], 40);
  }
  EXPECT_NE(slurp(out / "compare.md").find("tuned: cmaes 10 × 4 + bobyqa 25 %, seed 1, itae"), std::string::npos)
      << slurp(out / "compare.md");
}

TEST_F(CliTest, ABadPlantIsOneLineNamingTheFlagAndTheKey) {
  const fs::path out = dir_ / "out";
  { std::ofstream(dir_ / "neg.json") << R"({"friction": {"coulomb_Nm": -1}})"; }
  { std::ofstream(dir_ / "list.json") << "[1, 2]"; }
  for (const auto& [arg, expected] : std::vector<std::pair<std::string, std::string>>{
           {"nosuch", "--plant: expected realistic, ideal or a JSON file holding a plant object, got 'nosuch'"},
           {(dir_ / "neg.json").string(), "plant.friction.coulomb_Nm: expected a number >= 0, got -1"},
           {(dir_ / "list.json").string(), "expected a JSON object"}}) {
    const Result r = run("--headless --scenario circle-1 --plant '" + arg + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.code, 2) << arg;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "report.json"));
  }
  const Result delay = run("--headless --scenario circle-1 --plant realistic --set plant.sensing.delay_s=0.5 --out '" +
                           out.string() + "'");
  EXPECT_EQ(delay.code, 2);
  EXPECT_NE(delay.err.find("plant.sensing.delay_s: expected at most one sample period, 0.1 s, got 0.5"), std::string::npos)
      << delay.err;
}

TEST_F(CliTest, ABadSetIsOneLineNamingTheCaseTheSettingAndTheKey) {
  const fs::path out = dir_ / "out";
  for (const auto& [set, expected] : std::vector<std::pair<std::string, std::string>>{
           {"robot.mas_kg=1", "circle-1: --set robot.mas_kg=1: robot.mas_kg: unknown key"},
           {"simulation.duration_s=-5", "circle-1: --set simulation.duration_s=-5: simulation.duration_s: expected a number > 0, got -5"},
           {"robot.mass_kg", "--set: expected KEY.PATH=VALUE (e.g. robot.mass_kg=0.8): no '='"}}) {
    const Result r = run("--headless --scenario circle-1 --set '" + set + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.code, 2) << set;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "report.json"));
  }
  // Names are file names: a --set that gives two cases one name would make them overwrite each other.
  const Result same = run("--headless --scenario circle-1 --scenario circle-2 --set name=same --out '" + out.string() + "'");
  EXPECT_EQ(same.code, 2);
  EXPECT_EQ(lines(same.err), 1u) << same.err;
  EXPECT_NE(same.err.find("two cases would both be named 'same'"), std::string::npos) << same.err;
  EXPECT_FALSE(fs::exists(out));
  const Result window = run("--scenario circle-1 --set robot.mass_kg=0.8");
  EXPECT_EQ(window.code, 2);
  EXPECT_NE(window.err.find("--set: expected --headless with it"), std::string::npos) << window.err;
}

TEST_F(CliTest, DivergedCaseIsReportedAsDivergedWithExitOne) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --scenario line-1 --gains k1=5 --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 1) << r.err;
  const std::string text = slurp(out / "report.json");
  const nlohmann::json c = nlohmann::json::parse(text)["cases"][0];
  EXPECT_EQ(c["status"], "diverged");
  EXPECT_TRUE(c["mse"].is_null());
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(slurp(out / "line-1.csv").find("nan"), std::string::npos);
  EXPECT_NE(r.out.find("diverged at"), std::string::npos) << r.out;
}

TEST_F(CliTest, UnwritableOutputFolderIsExitTwoAndOneLine) {
  const fs::path blocker = dir_ / "file";
  std::ofstream(blocker) << "not a folder";
  const Result r = run("--headless --scenario circle-1 --out '" + (blocker / "sub").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

TEST_F(CliTest, AUserPathRunsAndItsReportSaysItHasNoPaperMse) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --no-figures --scenario corridor --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("paper x"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(no paper MSE columns: the paper reports its six cases only)"), std::string::npos) << r.out;
  EXPECT_NE(slurp(out / "report.md").find("No paper MSE: the paper reports its six cases only"), std::string::npos);
  // A bad recording, a bad path: one line naming the key, the file and the row.
  const fs::path csv = dir_ / "bad.csv";
  std::ofstream(csv) << "t,x,y\n0,0,0\n1,1,0\n2,2,0\n1.5,3,0\n";
  const Result bad = run("--headless --no-figures --scenario recorded-infinity --set 'trajectory.file=" + csv.string() +
                         "' --out '" + out.string() + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(lines(bad.err), 1u) << bad.err;
  EXPECT_NE(bad.err.find("trajectory.file: " + csv.string() + ": row 5: t = 1.5 s is before row 4's 2 s"), std::string::npos)
      << bad.err;
  const Result few = run("--headless --no-figures --scenario corridor --set "
                         "'trajectory.points=[[0,0],[1,0],[1,1]]' --out '" + out.string() + "'");
  EXPECT_EQ(few.code, 2);
  EXPECT_NE(few.err.find("trajectory.points: expected at least 6 waypoints, got 3"), std::string::npos) << few.err;
}

TEST_F(CliTest, ListVersionHelpAndTheWindowWithoutADisplay) {
  const Result list = run("--list-scenarios");
  EXPECT_EQ(list.code, 0);
  EXPECT_EQ(lines(list.out), 9u) << list.out;  // the paper's six and the three user paths
  EXPECT_NE(list.out.find("\ncorridor\t"), std::string::npos) << list.out;
  EXPECT_EQ(list.out.rfind("circle-1\t", 0), 0u);
  const Result version = run("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out.rfind("wmr-tuner ", 0), 0u);
  const Result help = run("--help");
  EXPECT_EQ(help.code, 0);
  for (const char* flag : {"--headless", "--scenario", "--controller", "--gains", "--duration", "--sample-period",
                           "--step", "--integrator", "--out", "--list-scenarios"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  for (const char* flag : {"--session-file", "--screenshot"}) EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  // The window on a machine with no display: one line that says so, exit code 2, no abort.
  const Result gui = run("", "", "");
  EXPECT_EQ(gui.code, 2);
  EXPECT_EQ(lines(gui.err), 1u) << gui.err;
  EXPECT_NE(gui.err.find("no display"), std::string::npos) << gui.err;
  EXPECT_NE(gui.err.find("--headless"), std::string::npos) << gui.err;
}

TEST_F(CliTest, WindowFlagsAreCheckedBeforeAnyWindowOpens) {
  // Each is one line naming the flag, exit code 2, whatever the display.
  const std::pair<std::string, std::string> cases[] = {
      {"--tune", "--tune"},
      {"--out x", "--out"},
      {"--gains Kp=2", "--gains"},
      {"--scenario circle-1 --scenario line-1", "--scenario"},
      {"--scenario paper", "--scenario"},
      {"--scenario nowhere.json", "nowhere.json"},
      {"--headless --session-file s.json", "--session-file"},
  };
  for (const auto& [args, named] : cases) {
    const Result r = run(args + " --screenshot '" + (dir_ / "shot.png").string() + "'");
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "shot.png")) << args;
  }
  // A bad session file: its name and the key at fault.
  std::ofstream(dir_ / "bad.json") << R"({"format": "wmr-tuner-session", "version": 1, "pso": {}})";
  const Result r = run("--session-file '" + (dir_ / "bad.json").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("bad.json: scenario"), std::string::npos) << r.err;
}

TEST_F(CliTest, ScreenshotOpensTheWindowDrawsTheFirstRunAndExits) {
  // The offscreen platform: the whole window, robot view through OSMesa, without an X server.
  const fs::path shot = dir_ / "window.png";
  const Result r = run("--scenario line-1 --screenshot '" + shot.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::string png = slurp(shot);
  ASSERT_GT(png.size(), 10000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

nlohmann::json reportIn(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "report.json")); }

TEST_F(CliTest, TuneWritesTunedGainsTheTuningObjectAndTheHistoryCsv) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --tune --scenario circle-1 --particles 10 --iterations 5 --seed 3 --threads 2 --out '" +
                       out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json c = reportIn(out)["cases"][0];
  const nlohmann::json& t = c["tuning"];
  EXPECT_EQ(t["preset"], "paper");
  EXPECT_EQ(t["seed"], 3);
  EXPECT_EQ(t["evaluations"], 50);
  EXPECT_EQ(t["status"], "completed");
  EXPECT_EQ(t["objective"], "itae");
  EXPECT_EQ(t["options"]["particles"], 10);
  EXPECT_EQ(t["options"]["c1"], 1.0);
  EXPECT_EQ(t["tuned_gains"].size(), 7u);
  EXPECT_GT(t["wall_time_s"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t["best_fitness"].get<double>(), c["itae"].get<double>());  // the tuned run's own ITAE
  const std::string csv = slurp(out / "circle-1-pso.csv");
  std::istringstream in(csv);
  std::string line, last;
  std::getline(in, line);
  EXPECT_EQ(line, "iteration,evaluations,best_fitness,mean_fitness,diversity,Kp,Ki,Kd,k1,k2,k3,k4");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 5u);
  EXPECT_EQ(last.rfind("5,50,", 0), 0u) << last;
  // The last row's gains (columns 6-12) are the report's gains, to the last bit.
  std::vector<double> cells;
  std::istringstream row(last);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
  ASSERT_EQ(cells.size(), 12u);
  const char* names[] = {"Kp", "Ki", "Kd", "k1", "k2", "k3", "k4"};
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(cells[5 + i], c["gains"][names[i]].get<double>()) << names[i];
  // Progress lines go to stderr (not a terminal here): one per iteration.
  EXPECT_EQ(lines(r.err), 5u) << r.err;
}

TEST_F(CliTest, TuneIsReproducibleWithTheSameSeedWhateverTheThreadCount) {
  const std::string common = "--headless --tune --scenario line-2 --particles 8 --iterations 4 --seed 11 ";
  ASSERT_EQ(run(common + "--threads 1 --out '" + (dir_ / "a").string() + "'").code, 0);
  ASSERT_EQ(run(common + "--threads 2 --out '" + (dir_ / "b").string() + "'").code, 0);
  EXPECT_EQ(reportIn(dir_ / "a")["cases"][0]["gains"], reportIn(dir_ / "b")["cases"][0]["gains"]);
  EXPECT_EQ(slurp(dir_ / "a" / "line-2-pso.csv"), slurp(dir_ / "b" / "line-2-pso.csv"));
}

TEST_F(CliTest, JointTuningGivesOneGainSetAndOneHistory) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --tune --joint --scenario circle-1 --scenario line-1 --particles 6 --iterations 3 "
                       "--tune-gains k1,k4 --bounds k1=0.1:1 --objective mse --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json cases = reportIn(out)["cases"];
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0]["gains"], cases[1]["gains"]);
  EXPECT_EQ(cases[0]["tuning"]["joint"], true);
  EXPECT_EQ(cases[0]["tuning"]["tuned_gains"], nlohmann::json({"k1", "k4"}));
  EXPECT_EQ(cases[0]["tuning"]["bounds"]["k1"], nlohmann::json({0.1, 1.0}));
  EXPECT_EQ(cases[0]["gains"]["k2"], 5.0);  // not tuned
  EXPECT_TRUE(fs::exists(out / "joint-pso.csv"));
  EXPECT_FALSE(fs::exists(out / "circle-1-pso.csv"));
}

TEST_F(CliTest, AJointTuningOfFopidCasesKeepsEachCasesOwnMemory) {
  // The memory is a setting of the case, not a tuned parameter: the joint best gains go on each
  // case with its own (before, every case took the first one's).
  const fs::path out = dir_ / "out";
  for (const auto& [name, memory] : {std::pair{"short", 50}, std::pair{"long", 400}}) {
    nlohmann::json j = wmr::scenarioToJson(wmr::loadScenarioFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/circle-1.json"));
    j["name"] = name;
    j["controller"]["name"] = "fopid";
    j["controller"]["fractional"] = {{"lambda", 1.0}, {"mu", 1.0}, {"memory", memory}};
    j["simulation"]["duration_s"] = 10.0;
    std::ofstream(dir_ / (std::string(name) + ".json")) << j.dump();
  }
  const Result r = run("--headless --no-figures --tune --joint --scenario '" + (dir_ / "short.json").string() +
                       "' --scenario '" + (dir_ / "long.json").string() +
                       "' --particles 4 --iterations 2 --tune-gains k1,lambda --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json cases = reportIn(out)["cases"];
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0]["scenario"]["controller"]["fractional"]["memory"], 50);
  EXPECT_EQ(cases[1]["scenario"]["controller"]["fractional"]["memory"], 400);
  EXPECT_EQ(cases[0]["scenario"]["controller"]["fractional"]["lambda"], cases[1]["scenario"]["controller"]["fractional"]["lambda"]);
}

TEST_F(CliTest, StallEndsATuningRunEarly) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("--headless --tune --scenario circle-1 --particles 4 --iterations 500 --stall 3 --out '" +
                out.string() + "'").code, 0);
  const nlohmann::json t = reportIn(out)["cases"][0]["tuning"];
  EXPECT_EQ(t["status"], "stalled");
  EXPECT_LT(t["iterations_done"].get<int>(), 500);
}

TEST_F(CliTest, TargetObjectiveReportsTheChannelsLeftOut) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("--headless --tune --scenario infinity-1 --objective target --particles 6 --iterations 2 --out '" +
                out.string() + "'").code, 0);
  const nlohmann::json t = reportIn(out)["cases"][0]["tuning"];
  ASSERT_EQ(t["targets"].size(), 1u);
  ASSERT_EQ(t["targets"][0]["left_out"].size(), 1u);
  EXPECT_EQ(t["targets"][0]["left_out"][0]["channel"], "y");
  EXPECT_DOUBLE_EQ(t["targets"][0]["left_out"][0]["floor"].get<double>(), 0.09 / 501);
}

TEST_F(CliTest, BadTuningOptionsAreOneLineAndExitTwo) {
  for (const char* args : {"--headless --tune --particles 0", "--headless --tune --bounds k1=3:1",
                           "--headless --tune --tune-gains Kq", "--headless --tune --preset fast",
                           "--headless --tune --objective speed", "--headless --particles 5",
                           "--headless --tune --c1 -1"}) {
    const Result r = run(std::string(args) + " --out '" + (dir_ / "o").string() + "'");
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << args;
  }
  EXPECT_EQ(run("--headless --tune --bounds k1=3:1").err, "wmr-tuner: --bounds.k1: expected lower < upper, got 3:1\n");
}

TEST_F(CliTest, InterruptStopsTuningAndStillWritesTheBestSoFar) {
  const fs::path out = dir_ / "out";
  // 10 particles: an iteration well under the 3 s even on a loaded machine (50 let a run under
  // ctest -j2 beside the window tests reach the signal with no iteration done).
  const Result r = run("--headless --tune --scenario circle-2 --particles 10 --iterations 100000 --threads 1 --out '" +
                           out.string() + "'",
                       // --foreground: one SIGINT, as one Ctrl-C. Without it timeout signals the child and
                       // then its whole process group, so the program got a second SIGINT in about half
                       // the runs, which rightly quits at once without writing (a second Ctrl-C).
                       "timeout --foreground --preserve-status -s INT 3");  // 3 s: the handler is installed long before
  EXPECT_EQ(r.code, 130) << r.err;
  const nlohmann::json c = reportIn(out)["cases"][0];
  EXPECT_EQ(c["tuning"]["status"], "cancelled");
  EXPECT_EQ(c["status"], "ok");
  EXPECT_GT(c["tuning"]["iterations_done"].get<int>(), 0);
  EXPECT_NE(r.err.find("interrupted"), std::string::npos);
}

/// Width and height from a PNG's IHDR chunk.
std::pair<int, int> pngSize(const std::string& png) {
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  if (png.size() < 24 || png.compare(1, 3, "PNG") != 0) return {0, 0};
  return {be32(16), be32(20)};
}

TEST_F(CliTest, FiguresInEveryFormatAtTheRequestedSizeWithFrames) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --scenario circle-1 --format png,svg,pdf --size 640x480 --dpi 100 --frames 3 --out '" +
                       out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* fig : {"trajectory", "position-error", "orientation-error", "velocity", "torque", "lyapunov", "robot"}) {
    const std::string base = std::string("circle-1-") + fig;
    EXPECT_EQ(pngSize(slurp(out / (base + ".png"))), std::make_pair(640, 480)) << fig;
    EXPECT_NE(slurp(out / (base + ".svg")).find("<svg"), std::string::npos) << fig;
    EXPECT_EQ(slurp(out / (base + ".pdf")).rfind("%PDF-", 0), 0u) << fig;
  }
  for (const char* frame : {"circle-1-frame-0001.png", "circle-1-frame-0002.png", "circle-1-frame-0003.png"})
    EXPECT_EQ(pngSize(slurp(out / frame)), std::make_pair(640, 480)) << frame;
  EXPECT_FALSE(fs::exists(out / "circle-1-frame-0004.png"));
  EXPECT_NE(slurp(out / "circle-1-frame-0001.png"), slurp(out / "circle-1-frame-0003.png"));
  EXPECT_FALSE(fs::exists(out / "cases.png"));  // one case: no table of cases
}

TEST_F(CliTest, MarkdownAndCsvReportsRecordScoresSettingsAndFigures) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("--headless --scenario circle-2 --scenario line-1 --gains k1=0.25 --out '" + out.string() + "'").code, 0);
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("## circle-2"), std::string::npos);
  EXPECT_NE(md.find("| channel | our MSE | paper's MSE | improvement |"), std::string::npos);
  EXPECT_NE(md.find("![circle-2-trajectory.png](circle-2-trajectory.png)"), std::string::npos);
  EXPECT_NE(md.find("k1 = 0.25"), std::string::npos);
  EXPECT_NE(md.find("wmr-tuner "), std::string::npos);
  const std::string csv = slurp(out / "report.csv");
  EXPECT_EQ(lines(csv), 3u);
  EXPECT_EQ(csv.rfind("case,trajectory,controller,status,diverged_at_s,mse_x,", 0), 0u);
  EXPECT_NE(csv.find("line-1,line,paper-pid,ok,,"), std::string::npos) << csv;
  // Two cases or more: their table, as the window's All cases dock shows it, at the figures' size.
  EXPECT_EQ(pngSize(slurp(out / "cases.png")), std::make_pair(1200, 800));
}

TEST_F(CliTest, NoFiguresWritesOnlyReports) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("--headless --scenario line-2 --no-figures --out '" + out.string() + "'").code, 0);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    ++files;
    EXPECT_NE(e.path().extension(), ".png");
  }
  EXPECT_EQ(files, 5u);  // line-2.csv, report.json, report.md, report.csv and the run's list, .wmr-tuner-run
}

TEST_F(CliTest, TuningAddsTheConvergenceFigure) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("--headless --tune --scenario circle-1 --particles 6 --iterations 4 --out '" + out.string() + "'").code, 0);
  EXPECT_EQ(pngSize(slurp(out / "circle-1-convergence.png")), std::make_pair(1200, 800));
  EXPECT_NE(slurp(out / "report.md").find("![PSO convergence](circle-1-convergence.png)"), std::string::npos);
}

TEST_F(CliTest, BadFigureOptionsAreOneLineAndExitTwo) {
  for (const char* args : {"--headless --format gif", "--headless --size 10x10", "--headless --size big",
                           "--headless --dpi 0", "--headless --frames -1"}) {
    const Result r = run(std::string(args) + " --out '" + (dir_ / "o").string() + "'");
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << args;
  }
}

TEST_F(CliTest, CompareWritesTheTableThreeReportAndOverlayFigures) {
  const fs::path out = dir_ / "out";
  const Result r = run("--headless --scenario infinity-2 --scenario line-1 --compare paper-pid,fopid,computed-torque "
                       "--tune --particles 8 --iterations 3 --seed 5 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json cmp = nlohmann::json::parse(slurp(out / "compare.json"));
  ASSERT_EQ(cmp["cases"].size(), 2u);
  const nlohmann::json& c = cmp["cases"][0];
  EXPECT_EQ(c["name"], "infinity-2");
  ASSERT_EQ(c["runs"].size(), 3u);
  EXPECT_EQ(c["runs"][1]["controller"], "fopid");
  EXPECT_EQ(c["runs"][1]["fractional"]["method"], "grunwald-letnikov");
  EXPECT_EQ(c["runs"][1]["fractional"]["memory_samples"], 1000);
  EXPECT_EQ(c["runs"][1]["tuning"]["tuned_gains"].size(), 9u);
  EXPECT_EQ(c["runs"][2]["tuning"]["tuned_gains"].size(), 4u);
  EXPECT_EQ(c["runs"][0]["tuning"]["seed"], 5);
  EXPECT_EQ(c["runs"][1]["tuning"]["evaluations"], c["runs"][0]["tuning"]["evaluations"]) << "the same budget";
  // The improvement of the first over another, computed from the two MSE values.
  for (const char* ch : {"x", "y", "theta"}) {
    const double first = c["channels"][ch]["mse"]["paper-pid"], other = c["channels"][ch]["mse"]["fopid"];
    EXPECT_NEAR(c["channels"][ch]["improvement_of_first_pct"]["fopid"].get<double>(), (other - first) / other * 100, 1e-9);
  }
  const std::string md = slurp(out / "compare.md");
  EXPECT_NE(md.find("| channel | MSE paper-pid | MSE fopid | MSE computed-torque | paper-pid vs fopid |"), std::string::npos);
  EXPECT_NE(md.find("Grünwald-Letnikov, memory 1000 samples = 100 s at T0 = 0.1 s"), std::string::npos);
  EXPECT_NE(md.find("![infinity-2-compare-trajectory.png](infinity-2-compare-trajectory.png)"), std::string::npos);
  EXPECT_EQ(lines(slurp(out / "compare.csv")), 1u + 2 * 3 * 3);
  for (const char* f : {"infinity-2-compare-trajectory.png", "line-1-compare-position-error.png",
                        "line-1-compare-orientation-error.png", "line-1-fopid.csv", "line-1-fopid-pso.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(slurp(out / "line-1-fopid-pso.csv").find(",k4,lambda,mu\n"), std::string::npos);
}

TEST_F(CliTest, CompareNeedsTwoKnownControllers) {
  for (const char* args : {"--headless --compare paper-pid", "--headless --compare paper-pid,lqr",
                           "--headless --compare fopid,fopid", "--headless --compare paper-pid,fopid --controller kinematic"}) {
    const Result r = run(std::string(args) + " --out '" + (dir_ / "o").string() + "'");
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
  }
}

// Hostile input: the classes an independent probe found (issue 11). Each run must end by itself
// within the `timeout` given (10 s; they take well under one), with 0, 1 (diverged) or 2 (one line
// naming the problem), never a signal.

TEST_F(CliTest, ANestingOfAHundredThousandArraysIsOneLineNotACrash) {
  const fs::path file = dir_ / "nested.json";
  std::ofstream(file) << std::string(100000, '[') << std::string(100000, ']');
  const Result r = run("--headless --no-figures --scenario '" + file.string() + "' --out '" + (dir_ / "out").string() + "'",
                       "timeout 10");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("nested deeper than 64 levels"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "report.json"));
}

TEST_F(CliTest, HugeAndTinyValuesInEveryNumberOfTheShippedScenariosEndPromptly) {
  // Every numeric leaf of three cases (each trajectory type) set to ±1e308 and 1e-308, figures on:
  // the robot view's grid and every other extent must stay bounded whatever the coordinates.
  std::size_t runs = 0;
  for (const char* name : {"circle-1", "infinity-1", "line-2"}) {
    const nlohmann::json base = nlohmann::json::parse(slurp(fs::path(WMR_SOURCE_SCENARIO_DIR) / (std::string(name) + ".json")));
    const nlohmann::json flat = base.flatten();
    for (const auto& [pointer, value] : flat.items()) {
      if (!value.is_number()) continue;
      for (const double hostile : {1e308, -1e308, 1e-308}) {
        nlohmann::json flat_edit = flat;
        flat_edit[pointer] = hostile;
        const fs::path file = dir_ / "hostile.json";
        std::ofstream(file) << flat_edit.unflatten().dump();
        const Result r = run("--headless --size 300x200 --scenario '" + file.string() + "' --out '" + (dir_ / "out").string() + "'",
                             "timeout 10");
        ++runs;
        EXPECT_TRUE(r.code == 0 || r.code == 1 || r.code == 2) << name << " " << pointer << " = " << hostile << ": exit " << r.code;
        if (r.code == 2) {
          EXPECT_EQ(lines(r.err), 1u) << name << " " << pointer << ": " << r.err;
        }
        if (r.code == 1) {
          EXPECT_NE(r.out.find("diverged"), std::string::npos) << name << " " << pointer;
        }
      }
    }
  }
  EXPECT_GT(runs, 150u);  // the three files hold about 25 numbers each
}

TEST_F(CliTest, ARunTooLongToBoundIsRefusedBeforeAnythingIsAllocated) {
  for (const char* args : {"--duration 1e7 --sample-period 0.001", "--duration 1e5 --sample-period 0.1 --step 0.0000001",
                           "--frames 1001", "--size 8000x8000 --frames 100"}) {
    const Result r = run(std::string("--headless --no-figures --scenario circle-1 ") + args + " --out '" +
                             (dir_ / "out").string() + "'",
                         "timeout 10");
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
  }
}

/// True when `file` is complete by its kind: JSON parses, a CSV or Markdown ends its last line, a
/// PNG ends with its IEND chunk, an SVG closes its root, a PDF ends with %%EOF.
bool complete(const fs::path& file) {
  const std::string text = slurp(file);
  const std::string ext = file.extension().string();
  if (text.empty()) return false;
  if (ext == ".json") return nlohmann::json::accept(text);
  if (ext == ".csv" || ext == ".md") return text.back() == '\n';
  if (ext == ".png") return text.size() >= 12 && text.compare(text.size() - 8, 4, "IEND") == 0;
  if (ext == ".svg") return text.find("</svg>") != std::string::npos;
  if (ext == ".pdf") return text.find("%%EOF") != std::string::npos;
  return false;
}

/// Every file of a folder by name, with its bytes.
std::map<std::string, std::string> folderSet(const fs::path& folder) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (const auto& entry : fs::directory_iterator(folder)) files[entry.path().filename().string()] = slurp(entry.path());
  return files;
}

/// The first difference between two sets of files, or "" when they are the same file by file.
std::string difference(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  for (const auto& [name, bytes] : a) {
    const auto it = b.find(name);
    if (it == b.end()) return name + " missing";
    if (it->second != bytes) return name + " differs";
  }
  for (const auto& [name, bytes] : b)
    if (!a.count(name)) return name + " is extra";
  return "";
}

TEST_F(CliTest, KillingTheRunAtRandomMomentsLeavesTheOldSetOrTheNewSetFileByFile) {
  // 50 SIGKILLs and 20 SIGTERMs at delays spread over a run's length (the six cases with every
  // figure as PNG and SVG, about 90 files; not PDF, whose bytes differ between two runs of the same
  // case: Qt embeds the creation time and orders the fonts as first used), each into a folder that holds
  // an earlier run of other gains and a case the new run does not have: after each, the folder is
  // the earlier set or the new set, compared file by file to the byte. A SIGTERM also leaves
  // nothing beside the folder.
  const fs::path out = dir_ / "out";
  const std::string figures = "--format png,svg --size 400x300 ";
  const std::string old_args = "--headless " + figures + "--scenario circle-1 --scenario oval-lap --gains k1=0.3 --out '" + out.string() + "'";
  const std::string args = "--headless " + figures + "--scenario paper --out '" + out.string() + "'";
  ASSERT_EQ(run(old_args).code, 0);
  const auto old_set = folderSet(out);
  // How long a whole run takes on this machine, so that the kills spread over it wherever it runs.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run(args).code, 0);
  const double first_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto new_set = folderSet(out);
  ASSERT_FALSE(difference(old_set, new_set).empty());
  for (const auto& [name, bytes] : new_set) {
    if (name == ".wmr-tuner-run") continue;
    EXPECT_TRUE(complete(out / name)) << name;
  }
  ASSERT_TRUE(new_set.count(".wmr-tuner-run") && old_set.count("oval-lap.csv") && !new_set.count("oval-lap.csv"));
  const auto restoreOld = [&] {
    for (const auto& e : fs::directory_iterator(dir_))  // what SIGKILLs left beside it
      if (e.path().filename().string().rfind(".out.wmr-", 0) == 0) fs::remove_all(e.path());
    fs::remove_all(out);
    fs::create_directories(out);
    for (const auto& [name, bytes] : old_set) std::ofstream(out / name, std::ios::binary) << bytes;
  };
  // The machine's speed moves (another test beside this one, a neighbour's load): a late kill
  // that finds the old set says the runs now take longer, and the spread follows them, up to
  // three times the first run's length.
  double whole_s = first_s;
  std::size_t killed = 0, old_kept = 0, new_found = 0, term_handled = 0;
  for (int i = 0; i < 70; ++i) {
    const bool term = i % 7 == 3 || i % 7 == 6;  // 20 of the 70
    restoreOld();
    // A fixed spread of moments from 5 % to 105 % of a run, most of them in its second half.
    const double fraction = 0.05 + static_cast<double>((i * 37) % 70) / 69.0;
    const double delay_s = whole_s * (fraction < 0.5 ? fraction : 0.5 + 0.55 * (fraction - 0.5) / 0.55);
    char prefix[64];
    std::snprintf(prefix, sizeof prefix, "timeout --preserve-status -s %s %.3f", term ? "TERM" : "KILL", delay_s);
    const Result r = run(args, prefix);
    const bool was_killed = r.code == 137 || r.code == 143;
    if (was_killed) ++killed;
    const auto now = folderSet(out);
    const std::string vs_old = difference(old_set, now), vs_new = difference(new_set, now);
    EXPECT_TRUE(vs_old.empty() || vs_new.empty())
        << "after a SIG" << (term ? "TERM" : "KILL") << " at " << delay_s << " s (exit " << r.code
        << "): a mix: against the old set " << vs_old << ", against the new " << vs_new;
    if (vs_old.empty()) {
      ++old_kept;
      if (was_killed && fraction > 0.9) whole_s = std::min(3.0 * first_s, 1.2 * whole_s);
    } else if (vs_new.empty()) {
      ++new_found;
    }
    if (term) {
      std::vector<std::string> beside;
      for (const auto& e : fs::directory_iterator(dir_))
        if (e.path().filename().string().rfind(".out.wmr-", 0) == 0) beside.push_back(e.path().filename().string());
      EXPECT_TRUE(beside.empty()) << "a SIGTERM at " << delay_s << " s left " << beside.front();
      // Handled by the watcher, which says so; a SIGTERM while the program is still loading (before
      // main) ends it by default, with nothing written yet and so nothing to clean.
      if (r.code == 143 && !r.err.empty()) {
        ++term_handled;
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find("terminated; no temporary left"), std::string::npos) << r.err;
      }
    }
  }
  EXPECT_GE(killed, 30u) << "most runs must really be killed mid-way, or the test proves nothing";
  EXPECT_GT(old_kept, 0u);
  EXPECT_GT(new_found, 0u) << "some runs must end after their swap";
  EXPECT_GT(term_handled, 0u) << "some SIGTERMs must reach the watcher";
}

TEST_F(CliTest, AnOutputFolderThatHoldsAnythingNoRunWroteIsRefusedBeforeTheRunAndKeptAsItWas) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("--headless --no-figures --scenario circle-1 --gains k1=0.3 --out '" + out.string() + "'").code, 0);
  fs::create_directory(out / "report.md.d");
  fs::remove(out / "report.md");
  fs::create_directory(out / "report.md");  // the issue's case: a folder where the report goes
  const auto before = folderSet(out);
  Result r = run("--headless --no-figures --scenario circle-1 --gains k1=0.6 --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("holds 'report.md' (a folder), which no run of wmr-tuner wrote"), std::string::npos) << r.err;
  EXPECT_EQ(difference(before, folderSet(out)), "");
  // The current folder, or one that holds it, is never replaced.
  r = run("--headless --no-figures --scenario circle-1 --out .", "cd '" + out.string() + "' &&");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out: '.' is the current folder or holds it"), std::string::npos) << r.err;
}

TEST_F(CliTest, AnErrorFoundAfterTheFlagsLeavesNoFolder) {
  const fs::path out = dir_ / "new" / "out";
  for (const char* args : {"--monte-carlo 10", "--tune --robust mean --iterations 2",
                           "--uncertain plant.robot.mass_kg=uniform:-2:-1 --monte-carlo 3"}) {
    const Result r = run(std::string("--headless --no-figures --scenario circle-1 ") + args + " --out '" + out.string() + "'");
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "new")) << args << ": an exit 2 created the folder";
  }
}

TEST_F(CliTest, CtrlCInAPlainRunEndsItAndLeavesTheFolderAsItWas) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("--headless --no-figures --scenario circle-1 --out '" + out.string() + "'").code, 0);
  const auto before = folderSet(out);
  // A long run (10^6 samples): the interrupt lands while it simulates.
  const Result r = run("--headless --no-figures --scenario circle-1 --duration 100000 --out '" + out.string() + "'",
                       "timeout --preserve-status -s INT 1.5");
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted; no temporary left"), std::string::npos) << r.err;
  EXPECT_EQ(difference(before, folderSet(out)), "");
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().filename().string().find(".out.wmr-"), std::string::npos);
}

}  // namespace
