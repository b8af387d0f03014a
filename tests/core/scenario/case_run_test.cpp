#include "scenario/case_run.hpp"

#include <gtest/gtest.h>

#include "io/scenario_io.hpp"
#include "support/paper_cases.hpp"

namespace wmr {
namespace {

// Issue 27 item 8: what is said beside a run's status, so that "ok" is never the only word.
TEST(RunRemarksTest, AnOkRunThatSaturatesOrSpinsIsToldSo) {
  // circle-1: R = 1 m, T = 20π s, so v_r = 2πR/T = 0.1 m/s and ω_r = 2π/T = 0.1 rad/s throughout.
  const Scenario paper = testing::loadPaperCase("circle-1");
  const CaseRun plain = runCase(paper);
  EXPECT_NEAR(plain.reference_peak_v, 0.1, 1e-12);
  EXPECT_NEAR(plain.reference_peak_omega, 0.1, 1e-12);
  // The paper's gains on the ideal plant: no drive to saturate, the peaks plain figures.
  std::vector<RunRemark> r = runRemarks(plain);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].text.rfind("peak |v| ", 0), 0u) << r[0].text;
  EXPECT_EQ(r[1].text.rfind("peak |ω| ", 0), 0u) << r[1].text;
  EXPECT_EQ(r[0].weight, RemarkWeight::Note);
  EXPECT_EQ(r[1].weight, RemarkWeight::Note);

  // Stiff gains on the realistic plant: "ok" by the divergence checks, yet the drives are at
  // their limit nearly all the time and the robot turns at tens of rad/s (over 10 × 1 rad/s).
  nlohmann::json j = scenarioToJson(paper);
  j["plant"] = nlohmann::json::parse(realisticPlantJson());
  Scenario stiff = scenarioFromJson(j);
  stiff.gains.Kp = 20;
  stiff.gains.k2 = stiff.gains.k3 = stiff.gains.k4 = 50;
  const CaseRun run = runCase(stiff);
  ASSERT_EQ(run.summary.status, RunStatus::Ok);
  ASSERT_GT(run.summary.saturationFraction(), 0.9);
  ASSERT_GT(run.summary.metrics.peak_omega, 10.0);
  r = runRemarks(run);
  ASSERT_EQ(r.size(), 3u);
  char expected[64];
  std::snprintf(expected, sizeof expected, "drives saturated %.0f %% of the time", 100.0 * run.summary.saturationFraction());
  EXPECT_EQ(r[0].text, expected);
  EXPECT_EQ(r[0].weight, RemarkWeight::Severe);
  EXPECT_EQ(r[2].weight, RemarkWeight::Severe);
  EXPECT_EQ(r[2].text, "peak |ω| " + formatSignificant(run.summary.metrics.peak_omega) + " rad/s (" +
                           formatSignificant(run.summary.metrics.peak_omega / run.reference_peak_omega) +
                           "× the reference's " + formatSignificant(run.reference_peak_omega) + ")");

  // The thresholds: a share of 2 % warns, 20 % is severe; a peak 3 × the floor warns.
  CaseRun edge = run;
  edge.summary.samples = 1000;
  edge.summary.saturated_samples = 19;
  EXPECT_EQ(runRemarks(edge)[0].weight, RemarkWeight::Note);
  EXPECT_EQ(runRemarks(edge)[0].text, "drives saturated 1.9 % of the time");
  edge.summary.saturated_samples = 20;
  EXPECT_EQ(runRemarks(edge)[0].weight, RemarkWeight::Warning);
  edge.summary.saturated_samples = 200;
  EXPECT_EQ(runRemarks(edge)[0].weight, RemarkWeight::Severe);
  edge.summary.metrics.peak_omega = 3.0;  // floor 1 rad/s: 3 × is still a plain figure
  EXPECT_EQ(runRemarks(edge)[2].weight, RemarkWeight::Note);
  edge.summary.metrics.peak_omega = 3.5;
  EXPECT_EQ(runRemarks(edge)[2].weight, RemarkWeight::Warning);
  // A diverged run's peaks are its divergence's: only the saturation is said.
  edge.summary.status = RunStatus::Diverged;
  EXPECT_EQ(runRemarks(edge).size(), 1u);
}

}  // namespace
}  // namespace wmr
