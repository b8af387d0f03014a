#include "common/value_check.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/demand.hpp"
#include "support/paper_cases.hpp"

namespace wmr {
namespace {

TEST(DemandTest, ABrokenInvariantThrowsALogicErrorNamingTheFileTheLineAndTheCondition) {
  const int line = __LINE__ + 2;
  try {
    WMR_DEMAND(1 + 1 == 3);
    FAIL() << "WMR_DEMAND(false) returned";
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("value_check_test.cpp:" + std::to_string(line)), std::string::npos) << what;
    EXPECT_NE(what.find("1 + 1 == 3"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(WMR_DEMAND(2 > 1));
}

TEST(ValueRuleTest, EachRuleNamesTheFieldAndTheValue) {
  const auto message = [](ValueRule rule, double v) {
    return testing::invalidArgumentMessage([&] { requireRule("f", rule, v); });
  };
  EXPECT_EQ(message(ValueRule::Finite, -3.5), "(no exception)");
  EXPECT_EQ(message(ValueRule::Finite, std::nan("")), "f: expected a finite number, got nan");
  EXPECT_EQ(message(ValueRule::NonNegative, 0.0), "(no exception)");
  EXPECT_EQ(message(ValueRule::NonNegative, -1e-300), "f: expected a number >= 0, got -1e-300");
  EXPECT_EQ(message(ValueRule::Positive, 0.0), "f: expected a number > 0, got 0");
  EXPECT_EQ(message(ValueRule::Positive, std::numeric_limits<double>::infinity()), "f: expected a number > 0, got inf");
  EXPECT_EQ(message(ValueRule::FractionalOrder, 1.99), "(no exception)");
  EXPECT_EQ(message(ValueRule::FractionalOrder, 2.0), "f: expected a number in (0, 2), got 2");
  EXPECT_EQ(message(ValueRule::FractionalOrder, 0.0), "f: expected a number in (0, 2), got 0");
}

}  // namespace
}  // namespace wmr
