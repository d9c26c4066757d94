#pragma once
// The measurement update of the iterated error-state Kalman filter (FAST-LIO2): the scan,
// undistorted into the LiDAR frame at the scan's end, is registered against the map by
// point-to-plane residuals.
//
// For each scan point p (LiDAR frame) the world point is q = R (R_IL p + t_IL) + t. Its 5 nearest
// map points give a plane if the farthest is within max_neighbour_distance and the fitted plane
// lies within max_plane_distance of all five; the residual is the signed distance z = n.q + d,
// kept while |z| <= max_residual_per_sqrt_range * sqrt(|p|) (far points carry more angular
// error). Each iteration solves, in information form (only a 23 x 23 system),
//   (J^T P^-1 J + H^T H / r) dx = -J^T P^-1 (x_j [-] x_prior) - H^T z / r
// and moves x_j by dx; J is the Jacobian of [-] at x_j (the rotation blocks are Jr^-1 of the
// attitude increments; the gravity block is taken as the identity). The 5-nearest search is
// repeated only after an iteration converges (every |dx_i| < convergence_threshold), as in
// FAST-LIO2; the update ends when it has converged twice (once on the new associations) or
// after max_iterations. The posterior covariance is (J^T P^-1 J + H^T H / r)^-1.
//
// A repeated search is skipped, exactly, for a point that cannot have changed neighbours: each
// search also finds the 6th nearest point (or knows there is none within the cut-off), and as
// long as the point has moved less than half the gap between its 5th and 6th neighbours (or
// the cut-off), no other map point can have come closer than any of the five.

#include <optional>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/kdtree/incremental_kdtree.hpp"
#include "slopenav/lio/local_map.hpp"
#include "slopenav/lio/navigation_state.hpp"
#include "slopenav/lio/plane_fit.hpp"

namespace slopenav::lio {

/// Map points per plane fit (FAST-LIO2's NUM_MATCH_POINTS).
inline constexpr int kPlaneNeighbours = 5;

struct RegistrationConfig {
  double max_neighbour_distance = 2.2360679775;    ///< m; sqrt(5), FAST-LIO2's 5 m^2
  double max_plane_distance = 0.1;                 ///< m
  double max_residual_per_sqrt_range = 1.0 / 9.0;  ///< m / sqrt(m); FAST-LIO2's s > 0.9 test
  double measurement_variance = 0.001;             ///< m^2 per residual (FAST-LIO2's LASER_POINT_COV)
  int max_iterations = 3;               ///< FAST-LIO2's Mid-360 launch value (its code's default is 4)
  double convergence_threshold = 1e-3;  ///< on every component of dx (m, rad, ...)
  int min_residuals = 20;               ///< fewer valid residuals: no update
  bool estimate_extrinsic = false;      ///< also estimate the LiDAR-IMU extrinsic

  /// Reads the `registration` section of lio.yaml.
  static RegistrationConfig fromYaml(const ConfigNode& node);
};

struct UpdateReport {
  bool applied = false;  ///< false when too few residuals were found (state unchanged)
  bool converged = false;
  int iterations = 0;
  int associations = 0;      ///< association passes over the scan
  std::size_t searches = 0;  ///< nearest-neighbour searches made (over all passes)
  int residuals = 0;         ///< valid residuals in the last iteration
  /// Smallest eigenvalues of the position and attitude blocks of H^T H / r (1/m^2, 1/rad^2).
  double min_position_information = 0.0;
  double min_attitude_information = 0.0;
};

/// d z / d dx over the first 12 error dimensions (position, attitude, LiDAR rotation, LiDAR
/// position) for the residual of LiDAR point `p_lidar` against a plane of normal `normal`.
Eigen::Matrix<double, 1, idx::kMeasuredDim> pointToPlaneJacobian(const NavigationState& state,
                                                                 const Vec3& p_lidar, const Vec3& normal);

class IteratedUpdate {
 public:
  explicit IteratedUpdate(const RegistrationConfig& config = {});

  /// Updates `state` and `covariance` (the propagated prior at the scan's end) with the scan
  /// points (LiDAR frame at the scan's end) against `map`.
  UpdateReport update(NavigationState& state, StateCovariance& covariance, const std::vector<Vec3>& scan,
                      const kdtree::IncrementalKdTree& map);

  const RegistrationConfig& config() const { return config_; }
  /// The map points found near each scan point by the last update's last search.
  const ScanNeighbours& neighbours() const { return neighbours_; }

 private:
  /// Searches neighbours and fits planes; `all` searches every point, otherwise only those
  /// that moved beyond their margin since their last search. Returns the searches made.
  std::size_t associate(const NavigationState& state, const std::vector<Vec3>& scan,
                        const kdtree::IncrementalKdTree& map, bool all);

  /// Dimensions of the IMU pose (position, attitude) at the head of the error state.
  static constexpr int kPoseDim = 6;

  /// Sums H^T H and H^T z over the gated residuals at `state` into the top-left Dim block of
  /// `hth` and head of `htz` (the rest is left as it is); returns how many residuals were used.
  template <int Dim>
  int accumulate(const NavigationState& state, const std::vector<Vec3>& scan,
                 Eigen::Matrix<double, idx::kMeasuredDim, idx::kMeasuredDim>& hth,
                 Eigen::Matrix<double, idx::kMeasuredDim, 1>& htz) const;

  RegistrationConfig config_;
  std::vector<std::optional<Plane>> planes_;
  std::vector<double> gates_;          // largest |residual| accepted for each point
  std::vector<Vec3> searched_at_;      // world position of each point at its last search
  std::vector<double> search_margin_;  // how far it may move before its neighbours may change
  ScanNeighbours neighbours_;
  std::vector<Vec3f> found_;
  std::vector<float> found_distances_;
};

}  // namespace slopenav::lio
