#include "io/report_io.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/paper_cases.hpp"

namespace wmr {
namespace {

using testing::loadPaperCase;

CaseResult reportedRun(const Scenario& s) { return CaseResult(runCase(s)); }

TEST(ReportIoTest, CsvHasTheExactHeaderAndOneRowPerSample) {
  const CaseResult r = reportedRun(loadPaperCase("circle-1"));
  const std::string csv = runCsv(r.log);
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,theta,x_r,y_r,theta_r,e1,e2,e3,v,omega,v_c,omega_c,tau_r,tau_l,lyapunov");
  std::string line;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 16);
  }
  EXPECT_EQ(rows, r.log.samples.size());
  // Numbers read back to the same doubles.
  std::istringstream again(csv);
  std::getline(again, line);
  std::getline(again, line);
  EXPECT_EQ(line.substr(0, line.find(',', 2)), "0,2.5");
}

TEST(ReportIoTest, ThePeaksInEveryReportAreTheTimeSeriesMaxima) {
  // The paper preset's tuned circle-1 gains (docs/tuning.md): far faster than the 0.1 m/s reference.
  Scenario s = loadPaperCase("circle-1");
  s.gains = {0.6981194739434561, 0, 0.0043503523765886735, 4.613783330334557, 65.32789623935453, 28.87926331172918,
             4.32100697220918};
  const CaseResult r = reportedRun(s);
  ASSERT_EQ(r.summary.status, RunStatus::Ok);
  // The maxima of |v|, |ω| and max(|τ_r|, |τ_l|) read back from the time series CSV.
  std::istringstream in(runCsv(r.log));
  const testing::CsvPeaks peaks = testing::peaksOfTimeSeriesCsv(in);
  const double v = peaks.v, omega = peaks.omega, tau = peaks.tau;
  EXPECT_GT(v, 0.5);  // the point of showing them: 5x the reference's speed
  const nlohmann::json j = caseReportJson(r);
  EXPECT_EQ(j["peak"]["v_mps"].get<double>(), v);
  EXPECT_EQ(j["peak"]["omega_radps"].get<double>(), omega);
  EXPECT_EQ(j["peak"]["tau_nm"].get<double>(), tau);
  const std::string csv = reportCsv({r}, "test");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",control_effort,peak_v_mps,peak_omega_radps,peak_tau_nm,Kp,"), std::string::npos) << header;
  EXPECT_NE(csv.find("," + formatNumber(v) + "," + formatNumber(omega) + "," + formatNumber(tau) + ","), std::string::npos);
  EXPECT_NE(reportMarkdown({r}, "test", {}).find("Peaks over the samples: |v| " + formatSignificant(v) + " m/s, |ω| " +
                                                   formatSignificant(omega) + " rad/s, wheel |τ| " + formatSignificant(tau) +
                                                   " N·m."),
            std::string::npos);
}

TEST(ReportIoTest, OkCaseReportsItsScoresAndSettings) {
  const CaseResult r = reportedRun(loadPaperCase("line-2"));
  const nlohmann::json j = caseReportJson(r);
  EXPECT_EQ(j["name"], "line-2");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_TRUE(j["diverged_at_s"].is_null());
  EXPECT_EQ(j["mse"]["x"].get<double>(), r.summary.metrics.mse_x);
  EXPECT_EQ(j["itae"].get<double>(), r.summary.metrics.itae);
  EXPECT_EQ(j["gains"]["k1"].get<double>(), r.scenario.gains.k1);
  EXPECT_EQ(j["integrator"], "rk4");
  EXPECT_DOUBLE_EQ(j["step_s"].get<double>(), 0.01);
  EXPECT_EQ(j["paper_mse"]["theta"].get<double>(), 4.06777214466495e-2);
}

TEST(ReportIoTest, DivergedCaseHasNullScoresAndNoNaNAnywhere) {
  Scenario s = loadPaperCase("line-1");
  s.gains.k1 = 5.0;
  const CaseResult r = reportedRun(s);
  ASSERT_EQ(r.summary.status, RunStatus::Diverged);
  const nlohmann::json j = reportJson({r}, "test");
  const nlohmann::json& c = j["cases"][0];
  EXPECT_EQ(c["status"], "diverged");
  EXPECT_GT(c["diverged_at_s"].get<double>(), 0.0);
  EXPECT_TRUE(c["mse"].is_null());
  EXPECT_TRUE(c["itae"].is_null());
  EXPECT_TRUE(c["peak"].is_null());  // a diverged run's peaks are its blow-up, not a score
  const std::string text = j.dump() + runCsv(r.log);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
}

// A score beyond a double (the control effort of a 1e300 kg robot: τ² overflows) is null in the
// JSON, an empty cell in the CSV and said in words in the Markdown, never "inf".
TEST(ReportIoTest, AScoreBeyondADoubleIsNeverPrintedAsInf) {
  Scenario s = loadPaperCase("circle-1");
  s.robot.mass_kg = 1e300;
  const CaseResult r = reportedRun(s);
  ASSERT_EQ(r.summary.status, RunStatus::Ok);
  ASSERT_FALSE(std::isfinite(r.summary.metrics.control_effort)) << "the premise: τ² overflowed";
  EXPECT_TRUE(caseReportJson(r)["control_effort"].is_null());
  EXPECT_TRUE(caseReportJson(r)["mse"]["x"].is_number());
  const std::string md = reportMarkdown({r}, "test", ReportFigures{});
  const std::string csv = reportCsv({r}, "test");
  EXPECT_NE(md.find("control effort overflow (beyond a double)"), std::string::npos) << md;
  for (const std::string& text : {md, csv, caseReportJson(r).dump()}) {
    EXPECT_EQ(text.find("inf"), std::string::npos) << text;
    EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  }
}

TEST(ReportIoTest, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "wmr_report_io_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto file = dir / "a.txt";
  writeFileAtomic(file, "first");
  writeFileAtomic(file, "second");
  std::ifstream in(file);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "second");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
  EXPECT_THROW(writeFileAtomic(dir / "missing" / "b.txt", "x"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

// A writer killed between the temporary file and the rename leaves FILE.tmp-PID; a later write of
// FILE removes it once it is ten minutes idle and that PID is gone, and leaves everything else.
TEST(ReportIoTest, AWriteRemovesOnlyTheIdleTemporaryOfADeadWriterOfTheSameFile) {
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / "wmr_report_io_stale_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const pid_t dead = ::fork();
  ASSERT_GE(dead, 0);
  if (dead == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(dead, nullptr, 0), dead);  // reaped: its PID names no process now
  const auto old_time = fs::file_time_type::clock::now() - std::chrono::hours(1);
  const auto make = [&](const std::string& name, bool idle) {
    std::ofstream(dir / name) << "half";
    if (idle) fs::last_write_time(dir / name, old_time);
  };
  const std::string dead_pid = std::to_string(dead);
  const std::string stale = "a.json.tmp-" + dead_pid;
  const std::string live = "a.json.tmp-" + std::to_string(::getppid());  // the test's parent runs
  const std::string other = "b.json.tmp-" + dead_pid;
  const std::string padded = "a.json.tmp-0" + dead_pid;
  make(stale, true);
  make(live, true);
  make(other, true);
  make(padded, true);
  make("a.json.tmp-12x", true);
  fs::create_directory(dir / ("a.json.tmp-" + std::to_string(dead + 1000000)));  // not a file
  // A temporary being written right now by a writer that kill() cannot see (another PID
  // namespace) is fresh: it stays whatever its PID says.
  const std::string fresh = "a.json.tmp-" + std::to_string(dead + 2000000);
  make(fresh, false);
  writeFileAtomic(dir / "a.json", "{}");
  EXPECT_FALSE(fs::exists(dir / stale));
  EXPECT_TRUE(fs::exists(dir / live));
  EXPECT_TRUE(fs::exists(dir / other)) << "another file's temporary is not this write's business";
  EXPECT_TRUE(fs::exists(dir / padded));
  EXPECT_TRUE(fs::exists(dir / "a.json.tmp-12x"));
  EXPECT_TRUE(fs::is_directory(dir / ("a.json.tmp-" + std::to_string(dead + 1000000))));
  EXPECT_TRUE(fs::exists(dir / fresh));
  EXPECT_TRUE(fs::exists(dir / "a.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wmr
