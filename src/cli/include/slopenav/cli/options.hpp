#pragma once
// The one way every `slopenav` command (fly, sim, experiments, campaign, bench ...) reads a
// number from its command line. The text goes through the strict parsers of
// common/parse_number.hpp, never through a conversion that wraps, saturates or lets NaN pass, and
// a bad value stops the parse with an error naming the option and what it allows:
//   --duration: expected a number in (0, 3600], got 'nan'
// The allowed values are appended to the option's help line.
//
// `Target` is the value's type, or a std::optional of it that stays empty when the option is
// not given (for "default: the scenario's" options).

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "slopenav/common/config.hpp"
#include "slopenav/common/parse_number.hpp"
#include "slopenav/common/time.hpp"

namespace slopenav::cli {

/// Registers `name` on `cmd`: `assign` gets the option's text and throws std::invalid_argument
/// when it is not allowed (turned into CLI11's validation error, so the command never runs).
/// `shown_default` is the default in the help ("" when none).
CLI::Option* addParsedOption(CLI::App& cmd, const std::string& name, const std::string& description,
                             const std::string& type_name, const std::string& shown_default,
                             std::function<void(const std::string&)> assign);

namespace detail {

template <typename T>
struct ValueOf {
  using type = T;
  static std::string shown(const T& value) { return fmt::format("{}", value); }
};
template <typename T>
struct ValueOf<std::optional<T>> {
  using type = T;
  static std::string shown(const std::optional<T>& value) {
    return value ? fmt::format("{}", *value) : std::string();
  }
};

}  // namespace detail

/// A finite number in `range`.
template <typename Target>
CLI::Option* addNumber(CLI::App& cmd, const std::string& name, Target& target, const std::string& description,
                       const Range& range) {
  static_assert(std::is_same_v<typename detail::ValueOf<Target>::type, double>);
  return addParsedOption(cmd, name, description + "; a number in " + range.describe(), "FLOAT",
                         detail::ValueOf<Target>::shown(target),
                         [&target, range](const std::string& text) { target = parseNumber(text, range); });
}

/// Simulated seconds: a finite number in (0, kMaxFlightSeconds], the scenarios' own cap.
template <typename Target>
CLI::Option* addDuration(CLI::App& cmd, const std::string& name, Target& target,
                         const std::string& description) {
  return addNumber(cmd, name, target, description, Range{0.0, kMaxFlightSeconds, true, false});
}

/// A whole number in [min, max] (which must fit the target's type).
template <typename Target>
CLI::Option* addInteger(CLI::App& cmd, const std::string& name, Target& target,
                        const std::string& description, std::int64_t min, std::int64_t max) {
  using Value = typename detail::ValueOf<Target>::type;
  static_assert(std::is_integral_v<Value> && std::is_signed_v<Value>);
  if (min > max || min < std::numeric_limits<Value>::min() || max > std::numeric_limits<Value>::max())
    throw std::logic_error("cli::addInteger: the bounds of " + name + " do not fit its type");
  return addParsedOption(
      cmd, name,
      description + "; a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "]", "INT",
      detail::ValueOf<Target>::shown(target), [&target, min, max](const std::string& text) {
        target = static_cast<Value>(parseInteger(text, min, max));
      });
}

/// A seed of random processes: 0 .. 2^64 - 1, written in decimal digits.
template <typename Target>
CLI::Option* addSeed(CLI::App& cmd, const std::string& name, Target& target, const std::string& description) {
  static_assert(std::is_same_v<typename detail::ValueOf<Target>::type, std::uint64_t>);
  return addParsedOption(cmd, name, description + "; a whole number in [0, 2^64 - 1]", "UINT",
                         detail::ValueOf<Target>::shown(target),
                         [&target](const std::string& text) { target = parseSeed(text); });
}

}  // namespace slopenav::cli
