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

TEST(DemandTest, ABrokenInvariantIsShownAsABugNeverAsBadInput) {
  // No handler of bad input (std::invalid_argument) takes it; shown, it says it is a bug.
  bool as_bad_input = false;
  try {
    try {
      WMR_DEMAND(false);
    } catch (const std::invalid_argument&) {
      as_bad_input = true;
    }
  } catch (const std::exception& e) {
    EXPECT_TRUE(isInternalError(e));
    EXPECT_EQ(failureText(e).rfind("internal error (a bug of WMR Tuner, please report it): ", 0), 0u) << failureText(e);
  }
  EXPECT_FALSE(as_bad_input);
  const std::invalid_argument bad("robot.mass_kg: expected a number > 0, got -1");
  EXPECT_FALSE(isInternalError(bad));
  EXPECT_EQ(failureText(bad), "robot.mass_kg: expected a number > 0, got -1");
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

TEST(QuotedTextTest, ShowsEveryByteAsTextAndCutsBetweenCharacters) {
  EXPECT_EQ(quotedText("abc"), "'abc'");
  EXPECT_EQ(quotedText(std::string_view("a\0b\tc\x7f", 6)), "'a\\x00b\\x09c\\x7f'");
  // UTF-8 whole; a lone continuation byte, an overlong lead and a sequence cut short are bytes.
  EXPECT_EQ(quotedText("±1e6 m → é"), "'±1e6 m → é'");
  EXPECT_EQ(quotedText("\x80\xc0\xaf\xe2\x86"), "'\\x80\\xc0\\xaf\\xe2\\x86'");
  // An overlong three-byte form, a surrogate and a code point above U+10FFFF: bytes too.
  EXPECT_EQ(quotedText("\xe0\x80\x80"), "'\\xe0\\x80\\x80'");
  EXPECT_EQ(quotedText("\xed\xa0\x80"), "'\\xed\\xa0\\x80'");
  EXPECT_EQ(quotedText("\xf4\x90\x80\x80"), "'\\xf4\\x90\\x80\\x80'");
  EXPECT_EQ(quotedText("\xf0\x9f\x98\x80"), "'\xf0\x9f\x98\x80'");  // U+1F600, whole
  // At most `most` characters, counted as characters (an escaped byte is one).
  EXPECT_EQ(quotedText("ééééé", 3), "'ééé…'");
  EXPECT_EQ(quotedText("\x01\x02\x03\x04", 2), "'\\x01\\x02…'");
  EXPECT_EQ(quotedText("abc", 3), "'abc'");
}

TEST(ParseDecimalTest, ReadsWhatAPersonTypesAndNothingElse) {
  // Each accepted text against the value written another way (a literal the compiler reads).
  EXPECT_EQ(parseDecimal("f", "0.5"), 0.5);
  EXPECT_EQ(parseDecimal("f", " -3 "), -3.0);
  EXPECT_EQ(parseDecimal("f", "+.25"), 0.25);
  EXPECT_EQ(parseDecimal("f", "5."), 5.0);
  EXPECT_EQ(parseDecimal("f", "5e-5"), 5e-5);
  EXPECT_EQ(parseDecimal("f", "4E-1"), 0.4);
  EXPECT_EQ(parseDecimal("f", "1e308"), 1e308);
  EXPECT_EQ(parseDecimal("f", "0e-400"), 0.0);  // zero written small is zero
  EXPECT_EQ(parseDecimal("f", "1e-310"), 1e-310);  // a subnormal is the number typed
  EXPECT_EQ(parseDecimal("f", "2.2250738585072014e-308"), std::numeric_limits<double>::min());
  const auto message = [](const char* text) {
    return testing::invalidArgumentMessage([&] { (void)parseDecimal("f", text); });
  };
  for (const char* bad : {"0x10", "0x1p3", "inf", "-inf", "nan", "", " ", "1e", "e5", ".", "+-1", "1,5", "1.5.2", "5e-5x",
                          "٣"})
    EXPECT_EQ(message(bad), "f: expected a decimal number such as 0.5, -3 or 5e-5, got '" + std::string(bad) + "'") << bad;
  EXPECT_EQ(message("1e400"), "f: expected a number of magnitude <= 1.8e308 (a double's largest), got '1e400'");
  EXPECT_EQ(message("-1e309"), "f: expected a number of magnitude <= 1.8e308 (a double's largest), got '-1e309'");
  EXPECT_EQ(message("+1e-400"), "f: expected 0 or a number of magnitude >= 4.9e-324 (smaller ones read as 0), got '+1e-400'");
  EXPECT_EQ(message(std::string(100, '7').append("x").c_str()).size(), std::string("f: expected a decimal number such as 0.5, -3 or 5e-5, got ''").size() + 64 + std::string("…").size());
  EXPECT_TRUE(looksDecimal("1e400"));
  EXPECT_FALSE(looksDecimal("rk45"));
}

}  // namespace
}  // namespace wmr
