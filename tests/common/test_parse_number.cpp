#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "error_message.hpp"
#include "slopenav/common/parse_number.hpp"

using namespace slopenav;

namespace {

std::string errorOf(const std::function<void()>& fn) { return test::messageOf<std::invalid_argument>(fn); }

const Range kSeconds{0.0, 3600.0, true, false};

}  // namespace

TEST(ParseNumber, ReadsDecimalAndExponentNotation) {
  EXPECT_EQ(parseNumber("1.5", kSeconds), 1.5);
  EXPECT_EQ(parseNumber("2e3", kSeconds), 2000.0);
  EXPECT_EQ(parseNumber("3600", kSeconds), 3600.0);
  EXPECT_EQ(parseNumber("-0.25", Range::closed(-1.0, 1.0)), -0.25);
}

TEST(ParseNumber, RejectsNonFiniteOutOfRangeAndPartialText) {
  for (const char* text : {"nan", "NaN", "inf", "-inf", "infinity", "1e308", "1e400", "1e10", "0", "-1", "",
                           "1.5s", " 1", "1 ", "0x10", "five"}) {
    SCOPED_TRACE(text);
    const std::string message = errorOf([&] { parseNumber(text, kSeconds); });
    EXPECT_EQ(message, "expected a number in (0, 3600], got '" + std::string(text) + "'");
  }
  // An unbounded range still takes no infinity, and prints its bounds readably.
  EXPECT_EQ(errorOf([] { parseNumber("inf", Range::positive()); }),
            "expected a number in (0, inf), got 'inf'");
  EXPECT_EQ(errorOf([] { parseNumber("-1", Range::closed(0.0, std::numeric_limits<double>::max())); }),
            "expected a number in [0, 1.79769e+308], got '-1'");
}

TEST(ParseInteger, ReadsTheWholeRangeAndRejectsOverflowAndFractions) {
  EXPECT_EQ(parseInteger("-5", -10, 10), -5);
  EXPECT_EQ(parseInteger("100000", 1, 100000), 100000);
  const std::int64_t max = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(parseInteger("9223372036854775807", 0, max), max);
  for (const char* text :
       {"9223372036854775808", "99999999999999999999", "100001", "0", "1.0", "1e3", "+1", ""}) {
    SCOPED_TRACE(text);
    EXPECT_EQ(errorOf([&] { parseInteger(text, 1, 100000); }),
              "expected a whole number in [1, 100000], got '" + std::string(text) + "'");
  }
}

TEST(ParseSeed, TakesEveryUint64AndNothingElse) {
  EXPECT_EQ(parseSeed("0"), 0u);
  EXPECT_EQ(parseSeed("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  // A negative seed must not wrap to 2^64 - 1, nor a 20-digit one saturate.
  for (const char* text : {"-1", "-5", "18446744073709551616", "99999999999999999999", "1.5", "7x", ""}) {
    SCOPED_TRACE(text);
    EXPECT_EQ(errorOf([&] { parseSeed(text); }),
              "expected a seed, a whole number in [0, 2^64 - 1], got '" + std::string(text) + "'");
  }
}
