#include "control/gains.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/paper_cases.hpp"

namespace wmr {
namespace {

TEST(GainsTest, IndexingFollowsThePapersOrder) {
  Gains g{1, 2, 3, 4, 5, 6, 7};
  for (std::size_t i = 0; i < Gains::kCount; ++i) EXPECT_DOUBLE_EQ(g[i], static_cast<double>(i + 1));
  EXPECT_EQ(parameterIndex("k3"), 5u);
  EXPECT_EQ(parameterIndex("Kd"), 2u);
  EXPECT_FALSE(parameterIndex("kp").has_value());
}

TEST(GainsTest, ValidationNamesTheGainAndValue) {
  Gains g;
  g.k2 = 0.0;
  EXPECT_EQ(testing::invalidArgumentMessage([&] { g.validate("controller.gains"); }),
            "controller.gains.k2: expected a number > 0, got 0");
  g = Gains{};
  g.Kd = std::nan("");
  EXPECT_EQ(testing::invalidArgumentMessage([&] { g.validate(); }),
            "gains.Kd: expected a number >= 0, got nan");
  g = Gains{};
  g.Ki = 0.0;  // zero PID gains are fine
  EXPECT_NO_THROW(g.validate());
}

}  // namespace
}  // namespace wmr
