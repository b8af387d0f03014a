// The plots' series of a run: the columns equal the values they stand for, and a decimated view
// keeps every pixel column's first, lowest, highest and last sample (issue 15: drawing at T0 =
// 0.001 s must cost the plot's width, not the run's 62 832 samples).

#include "plots/run_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

#include <gtest/gtest.h>
#include <qwt_scale_map.h>

#include "support/paper_cases.hpp"

namespace wmr::ui {
namespace {

QwtScaleMap map(double s1, double s2, double p1, double p2) {
  QwtScaleMap m;
  m.setScaleInterval(s1, s2);
  m.setPaintInterval(p1, p2);
  return m;
}

/// A time series with a spike every 997 samples, of `n` samples at 1 ms.
std::shared_ptr<const RunLog> spiky(std::size_t n) {
  auto log = std::make_shared<RunLog>();
  log->samples.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Sample& s = log->samples[i];
    s = Sample{};
    s.t = 0.001 * static_cast<double>(i);
    s.v = std::sin(0.01 * static_cast<double>(i)) + (i % 997 == 0 ? 5.0 : 0.0) - (i % 1499 == 0 ? 3.0 : 0.0);
    s.x = std::cos(1e-4 * static_cast<double>(i));
    s.y = std::sin(1e-4 * static_cast<double>(i));
  }
  return log;
}

TEST(RunColumnsTest, EachColumnIsTheValueItStandsFor) {
  auto log = std::make_shared<RunLog>();
  testing::simulate(testing::loadPaperCase("circle-1"), log.get());
  const RunColumns columns(*log);
  using namespace sample_value;
  for (const SampleValue value : {time, x, y, xRef, yRef, errorX, errorY, errorTheta, v, vCmd, omega, omegaCmd, tauR, tauL,
                                  lyapunov, xMeasured, yMeasured, tauRCommanded, tauLCommanded}) {
    const double* c = columns.column(value);
    ASSERT_NE(c, nullptr);
    ASSERT_EQ(columns.size(), log->samples.size());
    double low = value(log->samples[0]), high = low;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      ASSERT_EQ(c[i], value(log->samples[i])) << i;
      low = std::min(low, c[i]);
      high = std::max(high, c[i]);
    }
    EXPECT_EQ(columns.range(value), std::pair(low, high));
  }
  EXPECT_EQ(columns.column(distance), nullptr);  // the comparison's: read from the log
  // A series from the columns gives the same points as one from the log.
  const RunSeries from_columns(std::make_shared<RunColumns>(*log), log, time, errorX), from_log(log, time, errorX);
  ASSERT_EQ(from_columns.size(), from_log.size());
  for (std::size_t i = 0; i < from_log.size(); i += 37) EXPECT_EQ(from_columns.sample(i), from_log.sample(i));
  EXPECT_EQ(from_columns.boundingRect(), from_log.boundingRect());
}

TEST(RunColumnsTest, ALongRunsColumnsDoNotOverlapAndStartAtOtherOffsetsInAPage) {
  const auto log = spiky(62833);
  const RunColumns columns(*log);
  using namespace sample_value;
  const SampleValue values[] = {time, x, y, xRef, yRef, errorX, errorY, errorTheta, v, vCmd,
                                omega, omegaCmd, tauR, tauL, lyapunov, xMeasured, yMeasured, tauRCommanded, tauLCommanded};
  std::vector<const double*> starts;
  for (const SampleValue value : values) starts.push_back(columns.column(value));
  std::set<std::uintptr_t> offsets;
  for (std::size_t a = 0; a < starts.size(); ++a) {
    offsets.insert(reinterpret_cast<std::uintptr_t>(starts[a]) % 4096);
    for (std::size_t b = a + 1; b < starts.size(); ++b) {
      const auto gap = starts[a] < starts[b] ? starts[b] - starts[a] : starts[a] - starts[b];
      EXPECT_GE(static_cast<std::size_t>(gap), columns.size()) << a << ", " << b;
    }
  }
  // The 19 values of a row lie in 19 different cache-line slots of a page (not one L1 set).
  EXPECT_EQ(offsets.size(), starts.size());
  for (const std::uintptr_t o : offsets) EXPECT_EQ((o - *offsets.begin()) % 64, 0u);
}

TEST(RunColumnsTest, AnEmptyRunHasEmptyColumnsAndZeroRangesAndColumnsDoNotOverlap) {
  const RunColumns empty(RunLog{});
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_NE(empty.column(sample_value::v), nullptr);
  EXPECT_EQ(empty.range(sample_value::v), std::pair(0.0, 0.0));
  // One sample: every column holds it, and no two columns share their storage.
  RunLog one;
  one.samples.push_back(Sample{});
  one.samples[0].t = 1.5;
  one.samples[0].v = -2.0;
  const RunColumns columns(one);
  EXPECT_EQ(columns.column(sample_value::time)[0], 1.5);
  EXPECT_EQ(columns.column(sample_value::v)[0], -2.0);
  EXPECT_EQ(columns.range(sample_value::v), std::pair(-2.0, -2.0));
  EXPECT_NE(columns.column(sample_value::time), columns.column(sample_value::v));
}

TEST(RunSeriesTest, AViewOverTimeKeepsEveryColumnsFirstLowestHighestAndLast) {
  const auto log = spiky(62833);
  const RunSeries series(RunColumns::of(log), log, sample_value::time, sample_value::v);
  ASSERT_EQ(series.size(), 62833u);
  const int columns = 300;
  const double t0 = 0.0, t1 = log->samples.back().t;
  series.beginView(map(t0, t1, 10, 10 + columns), map(-4, 6, 200, 0));
  const std::vector<std::uint32_t>& kept = series.viewIndices();
  EXPECT_EQ(series.size(), kept.size());
  EXPECT_LE(kept.size(), RunSeries::kPointsPerColumn * columns + 2);
  EXPECT_GT(kept.size(), static_cast<std::size_t>(columns));
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_EQ(std::adjacent_find(kept.begin(), kept.end()), kept.end());  // no duplicates
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 62832u);
  // Per pixel column: the kept samples' lowest and highest are the column's.
  const double per_column = columns / (t1 - t0);
  std::vector<double> low(columns + 1, 1e300), high(columns + 1, -1e300), kept_low = low, kept_high = high;
  for (std::size_t i = 0; i < log->samples.size(); ++i) {
    const auto c = static_cast<std::size_t>(std::floor(log->samples[i].t * per_column));
    low[c] = std::min(low[c], log->samples[i].v);
    high[c] = std::max(high[c], log->samples[i].v);
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const QPointF p = series.sample(k);
    EXPECT_EQ(p.x(), log->samples[kept[k]].t);
    const auto c = static_cast<std::size_t>(std::floor(p.x() * per_column));
    kept_low[c] = std::min(kept_low[c], p.y());
    kept_high[c] = std::max(kept_high[c], p.y());
  }
  EXPECT_EQ(kept_low, low);
  EXPECT_EQ(kept_high, high);
  // Every spike is drawn.
  for (std::size_t i = 0; i < log->samples.size(); i += 997) EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), i)) << i;
  series.endView();
  EXPECT_EQ(series.size(), 62833u);  // outside a paint: every sample
  EXPECT_EQ(series.sample(5), QPointF(log->samples[5].t, log->samples[5].v));
}

TEST(RunSeriesTest, AZoomedViewKeepsOneSampleBeyondEachEdgeAndAShortRunIsWhole) {
  const auto log = spiky(62833);
  const RunSeries series(RunColumns::of(log), log, sample_value::time, sample_value::v);
  series.beginView(map(20.0, 30.0, 0, 200), map(-4, 6, 100, 0));
  const std::vector<std::uint32_t> kept = series.viewIndices();
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.front(), 19999u);  // the sample before t = 20 s
  EXPECT_EQ(kept.back(), 30001u);   // the one after t = 30 s
  series.endView();
  // 200 samples on 300 columns: drawn whole.
  const auto short_log = spiky(200);
  const RunSeries whole(RunColumns::of(short_log), short_log, sample_value::time, sample_value::v);
  whole.beginView(map(0, 0.2, 0, 300), map(-4, 6, 100, 0));
  EXPECT_TRUE(whole.viewIndices().empty());
  EXPECT_EQ(whole.size(), 200u);
  whole.endView();
}

TEST(RunSeriesTest, APathDropsOnlySamplesWithinHalfAPixelOfTheLastKept) {
  const auto log = spiky(62833);
  const RunSeries path(RunColumns::of(log), log, sample_value::x, sample_value::y);
  const QwtScaleMap xm = map(-1.2, 1.2, 0, 400), ym = map(-1.2, 1.2, 400, 0);
  path.beginView(xm, ym);
  const std::vector<std::uint32_t>& kept = path.viewIndices();
  ASSERT_FALSE(kept.empty());
  EXPECT_LT(kept.size(), 62833u / 10);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 62832u);
  // Between two kept samples, every dropped one was within half a pixel of the first of them.
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
    const Sample& a = log->samples[kept[k]];
    for (std::uint32_t i = kept[k] + 1; i < kept[k + 1]; ++i) {
      const Sample& s = log->samples[i];
      EXPECT_LT(std::abs(xm.transform(s.x) - xm.transform(a.x)), 0.5);
      EXPECT_LT(std::abs(ym.transform(s.y) - ym.transform(a.y)), 0.5);
    }
  }
  path.endView();
}

}  // namespace
}  // namespace wmr::ui
