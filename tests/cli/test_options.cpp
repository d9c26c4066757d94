#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "slopenav/cli/options.hpp"

using namespace slopenav;

namespace {

// A command with one option of each kind, as the slopenav commands declare them.
struct Command {
  CLI::App app{"test"};
  std::optional<double> duration;
  double scale = 1.0;
  int seeds = 10;
  std::optional<std::uint64_t> seed;

  Command() {
    cli::addDuration(app, "--duration", duration, "simulated seconds");
    cli::addNumber(app, "--scale", scale, "duration scale", Range::closed(0.01, 1.0));
    cli::addInteger(app, "--seeds", seeds, "variants", 1, 100000);
    cli::addSeed(app, "--seed", seed, "seed");
  }

  // The parse error's message, "" when the line parses.
  std::string parse(const std::string& line) {
    try {
      app.parse(line, false);
    } catch (const CLI::ParseError& e) {
      EXPECT_NE(e.get_exit_code(), 0);
      return e.what();
    }
    return "";
  }
};

}  // namespace

TEST(CliOptions, ValidValuesReachTheirTargets) {
  Command c;
  ASSERT_EQ(c.parse("--duration 12.5 --scale 0.5 --seeds 3 --seed 18446744073709551615"), "");
  EXPECT_EQ(c.duration, 12.5);
  EXPECT_EQ(c.scale, 0.5);
  EXPECT_EQ(c.seeds, 3);
  EXPECT_EQ(c.seed, std::numeric_limits<std::uint64_t>::max());
}

TEST(CliOptions, AbsentOptionalOptionsStayEmptyAndPlainOnesKeepTheirDefault) {
  Command c;
  ASSERT_EQ(c.parse(""), "");
  EXPECT_FALSE(c.duration.has_value());
  EXPECT_FALSE(c.seed.has_value());
  EXPECT_EQ(c.scale, 1.0);
  EXPECT_EQ(c.seeds, 10);
}

TEST(CliOptions, BadValuesAreErrorsNamingTheOptionAndWhatItAllows) {
  const std::pair<const char*, const char*> cases[] = {
      {"--duration nan", "--duration: expected a number in (0, 3600], got 'nan'"},
      {"--duration 1e10", "--duration: expected a number in (0, 3600], got '1e10'"},
      {"--duration 1e308", "--duration: expected a number in (0, 3600], got '1e308'"},
      {"--duration -1", "--duration: expected a number in (0, 3600], got '-1'"},
      {"--scale nan", "--scale: expected a number in [0.01, 1], got 'nan'"},
      {"--seeds 99999999999", "--seeds: expected a whole number in [1, 100000], got '99999999999'"},
      {"--seed -5", "--seed: expected a seed, a whole number in [0, 2^64 - 1], got '-5'"},
      {"--seed 99999999999999999999",
       "--seed: expected a seed, a whole number in [0, 2^64 - 1], got "
       "'99999999999999999999'"},
  };
  for (const auto& [line, message] : cases) {
    SCOPED_TRACE(line);
    Command c;
    EXPECT_EQ(c.parse(line), message);
    // Nothing half-parsed reaches the target.
    EXPECT_FALSE(c.duration.has_value());
    EXPECT_FALSE(c.seed.has_value());
  }
}

TEST(CliOptions, HelpShowsTheAllowedValuesAndDefaults) {
  Command c;
  const std::string help = c.app.help();
  EXPECT_NE(help.find("simulated seconds; a number in (0, 3600]"), std::string::npos) << help;
  EXPECT_NE(help.find("a whole number in [1, 100000]"), std::string::npos) << help;
  EXPECT_NE(help.find("=10"), std::string::npos) << help;  // the --seeds default
}
