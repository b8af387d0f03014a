// The sampler (docs/model.md §11): its unit points, the distributions' marginals and bounds, and
// the checks of the settings.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

#include <gtest/gtest.h>

#include "support/paper_cases.hpp"
#include "uncertainty/uncertainty.hpp"

namespace wmr {
namespace {

using testing::invalidArgumentMessage;

constexpr SamplingMethod kMethods[] = {SamplingMethod::Sobol, SamplingMethod::LatinHypercube, SamplingMethod::Random};

double meanOf(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }
double stdOf(const std::vector<double>& v) {
  const double m = meanOf(v);
  double s = 0.0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

std::vector<double> column(const std::vector<std::vector<double>>& points, std::size_t j) {
  std::vector<double> c;
  for (const auto& p : points) c.push_back(p[j]);
  return c;
}

TEST(SamplerTest, EveryMethodGivesPointsInsideTheOpenCubeAndTheSameForTheSameSeed) {
  for (const SamplingMethod m : kMethods) {
    const auto a = unitSamples(m, 5, 300, 7), b = unitSamples(m, 5, 300, 7), c = unitSamples(m, 5, 300, 8);
    ASSERT_EQ(a.size(), 300u);
    EXPECT_EQ(a, b) << samplingName(m);
    EXPECT_NE(a, c) << samplingName(m) << ": another seed, other points";
    for (const auto& p : a) {
      ASSERT_EQ(p.size(), 5u);
      for (const double u : p) {
        EXPECT_GT(u, 0.0);
        EXPECT_LT(u, 1.0);
      }
    }
    for (std::size_t j = 0; j < 5; ++j) EXPECT_NEAR(meanOf(column(a, j)), 0.5, 0.05) << samplingName(m) << " dim " << j;
  }
}

// The first 2^m Sobol points project onto each axis as the 2^m points j/2^m, so after the seeded
// shift modulo 1 every interval of length 1/2^m still holds exactly one of them.
TEST(SamplerTest, SobolAndLatinHypercubePutExactlyOnePointInEachStratumOfEachAxis) {
  for (const SamplingMethod m : {SamplingMethod::Sobol, SamplingMethod::LatinHypercube}) {
    const std::size_t n = 256;
    const auto points = unitSamples(m, 4, n, 3);
    for (std::size_t j = 0; j < 4; ++j) {
      std::set<std::size_t> strata;
      for (const auto& p : points) strata.insert(static_cast<std::size_t>(p[j] * static_cast<double>(n)));
      EXPECT_EQ(strata.size(), n) << samplingName(m) << " dim " << j;
    }
  }
  // Plain random values do not: about n (1 − 1/e) strata are hit.
  const auto random = unitSamples(SamplingMethod::Random, 1, 256, 3);
  std::set<std::size_t> strata;
  for (const auto& p : random) strata.insert(static_cast<std::size_t>(p[0] * 256.0));
  EXPECT_LT(strata.size(), 200u);
}

TEST(SamplerTest, SobolPairsAreSpreadOverTheSquare) {
  // A (t, m, 2)-net: every one of the 16 × 16 cells of the square holds at most a few of 256 points
  // (random points leave about 1/e of the cells empty).
  const auto points = unitSamples(SamplingMethod::Sobol, 2, 256, 1);
  std::vector<int> cells(256, 0);
  for (const auto& p : points) ++cells[static_cast<std::size_t>(p[0] * 16) * 16 + static_cast<std::size_t>(p[1] * 16)];
  EXPECT_LT(std::count(cells.begin(), cells.end(), 0), 40);
}

TEST(DistributionTest, UniformAndRelativeMapTheQuantilesLinearlyOntoTheirRanges) {
  Distribution uniform;
  uniform.kind = Distribution::Kind::Uniform;
  uniform.lower = 2.0;
  uniform.upper = 6.0;
  EXPECT_DOUBLE_EQ(uniform.valueAt(0.25, 100.0), 3.0);  // the nominal value plays no part
  EXPECT_NEAR(uniform.valueAt(0.0, 0.0), 2.0, 1e-12);
  EXPECT_NEAR(uniform.valueAt(1.0, 0.0), 6.0, 1e-12);
  Distribution relative;
  relative.fraction = 0.2;
  EXPECT_DOUBLE_EQ(relative.valueAt(0.5, 0.8), 0.8);
  EXPECT_NEAR(relative.valueAt(0.75, 0.8), 0.88, 1e-15);
  EXPECT_NEAR(relative.valueAt(1e-300, 0.8), 0.64, 1e-12);
}

TEST(DistributionTest, NormalMarginalsHaveTheirMeanAndSpreadAndTruncationKeepsTheBounds) {
  const auto points = unitSamples(SamplingMethod::Sobol, 1, 4096, 5);
  Distribution normal;
  normal.kind = Distribution::Kind::Normal;
  normal.sigma = 0.3;
  std::vector<double> v;
  for (const auto& p : points) v.push_back(normal.valueAt(p[0], 2.0));
  EXPECT_NEAR(meanOf(v), 2.0, 0.003);
  EXPECT_NEAR(stdOf(v), 0.3, 0.003);
  // Φ⁻¹ at known points: Φ⁻¹(0.975) = 1.959964.
  EXPECT_NEAR(normal.valueAt(0.975, 0.0), 0.3 * 1.959963984540054, 1e-9);
  EXPECT_NEAR(normal.valueAt(0.5, 1.0), 1.0, 1e-12);

  // Truncated to [m, ∞): a half-normal, mean m + σ √(2/π), nothing below m.
  Distribution half = normal;
  half.lower = 2.0;
  v.clear();
  for (const auto& p : points) v.push_back(half.valueAt(p[0], 2.0));
  EXPECT_GE(*std::min_element(v.begin(), v.end()), 2.0);
  EXPECT_NEAR(meanOf(v), 2.0 + 0.3 * std::sqrt(2.0 / std::numbers::pi), 0.003);
  // Truncated to [1.9, 2.05] with an explicit mean: within the bounds, and monotone in u.
  Distribution narrow = normal;
  narrow.mean = 2.0;
  narrow.lower = 1.9;
  narrow.upper = 2.05;
  double last = -1.0;
  for (double u = 0.0; u <= 1.0; u += 0.01) {
    const double x = narrow.valueAt(u, 99.0);
    EXPECT_GE(x, 1.9);
    EXPECT_LE(x, 2.05);
    EXPECT_GE(x, last);
    last = x;
  }
  // Far above the mean, where Φ rounds to 1: the truncated standard normal on [9, 12] is nearly an
  // exponential of rate 9 from 9 (Mills' ratio), so its median is about 9 + ln 2 / 9 = 9.077.
  Distribution far;
  far.kind = Distribution::Kind::Normal;
  far.sigma = 1.0;
  far.mean = 0.0;
  far.lower = 9.0;
  far.upper = 12.0;
  EXPECT_NEAR(far.valueAt(0.5, 0.0), 9.0 + std::log(2.0) / 9.0, 0.003);
  EXPECT_GT(far.valueAt(0.01, 0.0), 9.0);
  EXPECT_LT(far.valueAt(0.99, 0.0), 9.6);
  // A truncation far in the tail still keeps its bounds.
  Distribution tail = normal;
  tail.lower = 50.0;
  tail.upper = 51.0;
  EXPECT_GE(tail.valueAt(0.3, 0.0), 50.0);
  EXPECT_LE(tail.valueAt(0.3, 0.0), 51.0);
}

TEST(UncertaintySettingsTest, BadSettingsAreRefusedNamingTheField) {
  UncertaintySettings u;
  EXPECT_NE(invalidArgumentMessage([&] { u.validate(); }).find("uncertainty.parameters"), std::string::npos);
  u.parameters.push_back({"robot.mass_kg", {}});
  u.parameters.front().distribution.fraction = 0.1;
  EXPECT_EQ(invalidArgumentMessage([&] { u.validate(); }), "(no exception)");
  u.parameters.front().distribution.fraction = -0.1;
  EXPECT_NE(invalidArgumentMessage([&] { u.validate(); }).find("uncertainty.parameters.robot.mass_kg.relative"),
            std::string::npos);
  u.parameters.front().distribution.fraction = 0.1;
  u.parameters.push_back(u.parameters.front());
  EXPECT_NE(invalidArgumentMessage([&] { u.validate(); }).find("one distribution per key"), std::string::npos);
  u.parameters.pop_back();
  u.samples = 0;
  EXPECT_NE(invalidArgumentMessage([&] { u.validate(); }).find("uncertainty.samples"), std::string::npos);
  u.samples = 10;
  Distribution n;
  n.kind = Distribution::Kind::Normal;
  n.sigma = 0.0;
  u.parameters.push_back({"initial.x_m", n});
  EXPECT_NE(invalidArgumentMessage([&] { u.validate(); }).find("initial.x_m.normal"), std::string::npos);
  u.parameters.back().distribution.sigma = 0.1;
  u.parameters.back().distribution.lower = 1.0;
  u.parameters.back().distribution.upper = 1.0;
  EXPECT_NE(invalidArgumentMessage([&] { u.validate(); }).find("lower < upper"), std::string::npos);
}

TEST(UncertaintySettingsTest, NoiseSeedsDifferPerSampleAndStayBelowTwoToThe53) {
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < 1000; ++i) {
    const std::uint64_t s = sampleNoiseSeed(1, i);
    EXPECT_LT(s, std::uint64_t{1} << 53);
    seeds.insert(s);
  }
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(sampleNoiseSeed(1, 0), sampleNoiseSeed(2, 0));
}

}  // namespace
}  // namespace wmr
