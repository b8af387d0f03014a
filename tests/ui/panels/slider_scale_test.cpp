#include <cmath>

#include <gtest/gtest.h>

#include "panels/gains_panel.hpp"

namespace wmr::ui {
namespace {

TEST(SliderScaleTest, LogWhereTheRangeSpansTwoDecades) {
  EXPECT_TRUE(SliderScale::forRange(0.1, 10).log);
  EXPECT_TRUE(SliderScale::forRange(0.01, 5).log);
  EXPECT_FALSE(SliderScale::forRange(0.0, 5).log);   // 0 cannot be on a log scale
  EXPECT_FALSE(SliderScale::forRange(0.2, 1.8).log);
}

TEST(SliderScaleTest, EndsMiddleAndInverse) {
  const SliderScale log = SliderScale::forRange(0.1, 10);
  EXPECT_DOUBLE_EQ(log.valueAt(0), 0.1);
  EXPECT_DOUBLE_EQ(log.valueAt(SliderScale::kSteps), 10.0);
  EXPECT_NEAR(log.valueAt(SliderScale::kSteps / 2), 1.0, 1e-12);  // the geometric middle
  const SliderScale lin = SliderScale::forRange(0.0, 5.0);
  EXPECT_DOUBLE_EQ(lin.valueAt(SliderScale::kSteps / 2), 2.5);
  for (const SliderScale& s : {log, lin})
    for (int p = 0; p <= SliderScale::kSteps; p += 37) EXPECT_EQ(s.positionOf(s.valueAt(p)), p);
  EXPECT_EQ(log.positionOf(1000.0), SliderScale::kSteps);  // beyond the range: the end
  EXPECT_EQ(log.positionOf(0.0), 0);
  EXPECT_EQ(lin.positionOf(-1.0), 0);
}

}  // namespace
}  // namespace wmr::ui
