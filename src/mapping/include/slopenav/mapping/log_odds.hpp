#pragma once
// Fixed-point log-odds and the ONE classification of a cell's probability into Occupied,
// Unknown and Known Free, used by the queries and by every counter alike.
//
// Log-odds are stored as int16 in units of 1/1000 (resolution 0.001, range +-32.7, far beyond
// any clamp a configuration allows). The measurement increments and the thresholds are
// quantised with the same rounding, so the relations the configuration intends survive
// quantisation exactly: with the defaults one miss from Unknown (L = 0) lands exactly on
// l_free = logit(0.4) = logit(p_miss), and the cell is Known Free after one miss.
//
// Convention: Occupied iff L >= l_occ; Known Free iff L <= l_free; Unknown otherwise.

#include <cstdint>

#include "slopenav/mapping/map_config.hpp"
#include "slopenav/mapping/map_query.hpp"

namespace slopenav::mapping {

using LogOdds = std::int16_t;

class LogOddsModel {
 public:
  static constexpr double kUnitsPerLogOdds = 1000.0;

  /// The configuration must be valid (MapConfig::fromYaml checks it); throws
  /// std::invalid_argument otherwise.
  explicit LogOddsModel(const ProbabilityConfig& config);

  /// Quantised log(p / (1 - p)).
  static LogOdds quantise(double probability);
  static double probabilityOf(LogOdds l);

  Occupancy classify(LogOdds l) const {
    if (l >= occupied_threshold_) return Occupancy::Occupied;
    if (l <= free_threshold_) return Occupancy::Free;
    return Occupancy::Unknown;
  }

  /// The fused value after one hit or one miss, clamped.
  LogOdds afterHit(LogOdds l) const { return clamped(l + hit_); }
  LogOdds afterMiss(LogOdds l) const { return clamped(l + miss_); }

  LogOdds hitIncrement() const { return hit_; }
  LogOdds missIncrement() const { return miss_; }
  LogOdds occupiedThreshold() const { return occupied_threshold_; }
  LogOdds freeThreshold() const { return free_threshold_; }
  LogOdds clampMin() const { return min_; }
  LogOdds clampMax() const { return max_; }

 private:
  LogOdds clamped(int l) const { return static_cast<LogOdds>(l < min_ ? min_ : (l > max_ ? max_ : l)); }

  LogOdds hit_, miss_, min_, max_, occupied_threshold_, free_threshold_;
};

}  // namespace slopenav::mapping
