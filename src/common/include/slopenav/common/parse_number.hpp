#pragma once
// Numbers a person typed: command-line options, shard labels. The whole text must be the number
// (no leading or trailing characters), and a value outside what is allowed is an error, never
// clamped, wrapped or rounded to a bound. Each parser throws std::invalid_argument saying what is
// allowed and what was given, e.g. "expected a number in (0, 3600], got 'nan'"; the caller adds
// the name of the input.

#include <cstdint>
#include <string_view>

#include "slopenav/common/config.hpp"

namespace slopenav {

/// A finite decimal number in `range` ("1.5", "2e3", "-0.25"); "nan", "inf", "1e400", "" and
/// "1.5s" are errors.
double parseNumber(std::string_view text, const Range& range);

/// A whole number in [min, max], decimal digits with an optional leading '-'.
std::int64_t parseInteger(std::string_view text, std::int64_t min, std::int64_t max);

/// A seed: decimal digits only, 0 .. 2^64 - 1 ("-1" and a 21-digit number are errors).
std::uint64_t parseSeed(std::string_view text);

}  // namespace slopenav
