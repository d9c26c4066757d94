#include "slopenav/common/parse_number.hpp"

#include <fmt/format.h>

#include <charconv>
#include <stdexcept>
#include <system_error>

namespace slopenav {

namespace {

// The whole of `text` as a T, or nothing (empty, trailing characters, out of T's range).
template <typename T>
bool parseWhole(std::string_view text, T& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return !text.empty() && error == std::errc() && stop == end;
}

}  // namespace

double parseNumber(std::string_view text, const Range& range) {
  double value = 0.0;
  if (!parseWhole(text, value) || !range.contains(value))
    throw std::invalid_argument(fmt::format("expected a number in {}, got '{}'", range.describe(), text));
  return value;
}

std::int64_t parseInteger(std::string_view text, std::int64_t min, std::int64_t max) {
  std::int64_t value = 0;
  if (!parseWhole(text, value) || value < min || value > max)
    throw std::invalid_argument(fmt::format("expected a whole number in [{}, {}], got '{}'", min, max, text));
  return value;
}

std::uint64_t parseSeed(std::string_view text) {
  // from_chars takes no sign for an unsigned type, so "-1" cannot wrap to 2^64 - 1.
  std::uint64_t value = 0;
  if (!parseWhole(text, value))
    throw std::invalid_argument(
        fmt::format("expected a seed, a whole number in [0, 2^64 - 1], got '{}'", text));
  return value;
}

}  // namespace slopenav
