#include "control/controller_params.hpp"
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

namespace wmr {
namespace {

TEST(GainsTest, ABadIndexIsAnInternalErrorNotTheLastGain) {
  Gains g;
  EXPECT_THROW((void)g[Gains::kCount], std::logic_error);
  ControllerParams p;
  EXPECT_THROW(p.set(ControllerParams::kCount, 1.0), std::logic_error);
  EXPECT_THROW((void)p.get(ControllerParams::kCount), std::logic_error);
  p.set(ControllerParams::kMu, 0.7);
  EXPECT_EQ(p.fractional.mu, 0.7);
  EXPECT_EQ(p.fractional.lambda, 1.0);  // the neighbour is untouched
}

}  // namespace
}  // namespace wmr
