#include "slopenav/mapping/log_odds.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace slopenav::mapping {

LogOdds LogOddsModel::quantise(double probability) {
  if (!(probability > 0.0 && probability < 1.0)) {
    throw std::invalid_argument(fmt::format("log-odds of probability {} (must be in (0, 1))", probability));
  }
  const double units = std::round(std::log(probability / (1.0 - probability)) * kUnitsPerLogOdds);
  if (std::fabs(units) > std::numeric_limits<LogOdds>::max()) {
    throw std::invalid_argument(fmt::format("log-odds of probability {} do not fit 16 bits", probability));
  }
  return static_cast<LogOdds>(units);
}

double LogOddsModel::probabilityOf(LogOdds l) { return 1.0 / (1.0 + std::exp(-l / kUnitsPerLogOdds)); }

LogOddsModel::LogOddsModel(const ProbabilityConfig& config)
    : hit_(quantise(config.p_hit)),
      miss_(quantise(config.p_miss)),
      min_(quantise(config.p_min)),
      max_(quantise(config.p_max)),
      occupied_threshold_(quantise(config.p_occ)),
      free_threshold_(quantise(config.p_free)) {
  // The prior (0) must be Unknown, a hit must raise and a miss lower the value, and the clamp
  // must leave both classes reachable.
  if (!(free_threshold_ < 0 && occupied_threshold_ > 0 && hit_ > 0 && miss_ < 0 && min_ <= free_threshold_ &&
        max_ >= occupied_threshold_)) {
    throw std::invalid_argument(
        "probability configuration: needs p_min <= p_free < 0.5 < p_occ <= p_max, p_miss < 0.5 < p_hit");
  }
}

}  // namespace slopenav::mapping
