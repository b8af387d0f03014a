// End-to-end tests of the wmr-tuner executable: exit codes, the one-line errors, and the files.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
    dir_ = fs::temp_directory_path() / ("wmr_cli_test_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) const {
    const std::string cmd = std::string("QT_QPA_PLATFORM=offscreen '") + WMR_TUNER_BINARY + "' " + args + " >'" +
                            (dir_ / "stdout").string() + "' 2>'" + (dir_ / "stderr").string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(dir_ / "stdout");
    r.err = slurp(dir_ / "stderr");
    return r;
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
  for (const Case& c : {Case{"--headless --gains Kp=abc", "wmr-tuner: --gains Kp: expected a finite number, got 'abc'\n"},
                        Case{"--headless --gains Kq=1", "wmr-tuner: --gains: expected a gain name among Kp Ki Kd k1 k2 k3 k4, got 'Kq'\n"},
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

TEST_F(CliTest, ListVersionHelpAndNoGuiYet) {
  const Result list = run("--list-scenarios");
  EXPECT_EQ(list.code, 0);
  EXPECT_EQ(lines(list.out), 6u) << list.out;
  EXPECT_EQ(list.out.rfind("circle-1\t", 0), 0u);
  const Result version = run("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out.rfind("wmr-tuner ", 0), 0u);
  const Result help = run("--help");
  EXPECT_EQ(help.code, 0);
  for (const char* flag : {"--headless", "--scenario", "--controller", "--gains", "--duration", "--sample-period",
                           "--step", "--integrator", "--out", "--list-scenarios"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
  const Result gui = run("");
  EXPECT_EQ(gui.code, 2);
  EXPECT_EQ(lines(gui.err), 1u);
}

}  // namespace
