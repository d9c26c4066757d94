#include "slopenav/lio/iterated_update.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "slopenav/lio/so3.hpp"

namespace slopenav::lio {

namespace {

using MeasuredMatrix = Eigen::Matrix<double, idx::kMeasuredDim, idx::kMeasuredDim>;
using MeasuredVector = Eigen::Matrix<double, idx::kMeasuredDim, 1>;

double smallestEigenvalue(const Mat3& m) {
  Eigen::SelfAdjointEigenSolver<Mat3> eigen;
  eigen.computeDirect(m, Eigen::EigenvaluesOnly);
  return eigen.eigenvalues()(0);
}

// Makes the rows and columns of the dimensions that are not estimated inert: identity on the
// diagonal, zero elsewhere, so that solving leaves them at zero.
void pinInactive(StateCovariance& m, bool estimate_extrinsic) {
  if (estimate_extrinsic) return;
  for (int i = idx::kLidarRotation; i < idx::kLidarPosition + 3; ++i) {
    m.row(i).setZero();
    m.col(i).setZero();
    m(i, i) = 1.0;
  }
}

}  // namespace

RegistrationConfig RegistrationConfig::fromYaml(const ConfigNode& node) {
  RegistrationConfig c;
  node.read("max_neighbour_distance", c.max_neighbour_distance, Range{0.0, 100.0, true, false});
  node.read("max_plane_distance", c.max_plane_distance, Range{0.0, 10.0, true, false});
  node.read("max_residual_per_sqrt_range", c.max_residual_per_sqrt_range, Range::positive());
  node.read("measurement_variance", c.measurement_variance, Range::positive());
  node.read("max_iterations", c.max_iterations, 1, 100);
  node.read("convergence_threshold", c.convergence_threshold, Range::positive());
  node.read("min_residuals", c.min_residuals, 6, 1000000);
  node.read("estimate_extrinsic", c.estimate_extrinsic);
  return c;
}

namespace {

// The state's rotations as matrices, taken once per iteration rather than as quaternion
// products per point.
struct MeasurementFrame {
  explicit MeasurementFrame(const NavigationState& state)
      : attitude(state.attitude.toRotationMatrix()),
        lidar_rotation(state.lidar_rotation.toRotationMatrix()),
        lidar_position(state.lidar_position),
        lidar_to_world(attitude * lidar_rotation),
        lidar_origin(attitude * state.lidar_position + state.position) {}

  Mat3 attitude;        // IMU to world
  Mat3 lidar_rotation;  // LiDAR to IMU
  Vec3 lidar_position;  // LiDAR origin, IMU frame
  Mat3 lidar_to_world;
  Vec3 lidar_origin;  // world
};

// The first Dim entries of d z / d dx (Dim = 6: the IMU pose only; 12: the extrinsic too).
template <int Dim>
Eigen::Matrix<double, Dim, 1> planeJacobian(const MeasurementFrame& f, const Vec3& p_lidar,
                                            const Vec3& normal) {
  const Vec3 n_imu = f.attitude.transpose() * normal;
  const Vec3 p_imu = f.lidar_rotation * p_lidar + f.lidar_position;
  Eigen::Matrix<double, Dim, 1> h;
  h.template segment<3>(idx::kPosition) = normal;
  h.template segment<3>(idx::kAttitude) = p_imu.cross(n_imu);
  if constexpr (Dim == idx::kMeasuredDim) {
    h.template segment<3>(idx::kLidarRotation) = p_lidar.cross(f.lidar_rotation.transpose() * n_imu);
    h.template segment<3>(idx::kLidarPosition) = n_imu;
  }
  return h;
}

}  // namespace

Eigen::Matrix<double, 1, idx::kMeasuredDim> pointToPlaneJacobian(const NavigationState& state,
                                                                 const Vec3& p_lidar, const Vec3& normal) {
  return planeJacobian<idx::kMeasuredDim>(MeasurementFrame(state), p_lidar, normal).transpose();
}

IteratedUpdate::IteratedUpdate(const RegistrationConfig& config) : config_(config) {}

// With a fixed extrinsic only the first kPoseDim (IMU pose) dimensions are accumulated: the
// others are pinned and their rows of H^T H never used, so the rank-one updates shrink from
// 12 x 12 to 6 x 6.
template <int Dim>
int IteratedUpdate::accumulate(const NavigationState& state, const std::vector<Vec3>& scan,
                               Eigen::Matrix<double, idx::kMeasuredDim, idx::kMeasuredDim>& hth,
                               Eigen::Matrix<double, idx::kMeasuredDim, 1>& htz) const {
  const MeasurementFrame frame(state);
  Eigen::Matrix<double, Dim, Dim> hth_sum = Eigen::Matrix<double, Dim, Dim>::Zero();
  Eigen::Matrix<double, Dim, 1> htz_sum = Eigen::Matrix<double, Dim, 1>::Zero();
  int residuals = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!planes_[i]) continue;
    const Vec3& normal = planes_[i]->normal;
    const double z = planes_[i]->signedDistance(frame.lidar_to_world * scan[i] + frame.lidar_origin);
    if (std::fabs(z) > gates_[i]) continue;
    const Eigen::Matrix<double, Dim, 1> h = planeJacobian<Dim>(frame, scan[i], normal);
    hth_sum.noalias() += h * h.transpose();
    htz_sum.noalias() += h * z;
    ++residuals;
  }
  hth.template topLeftCorner<Dim, Dim>() = hth_sum;
  htz.template head<Dim>() = htz_sum;
  return residuals;
}

std::size_t IteratedUpdate::associate(const NavigationState& state, const std::vector<Vec3>& scan,
                                      const kdtree::IncrementalKdTree& map, bool all) {
  if (all) {
    planes_.assign(scan.size(), std::nullopt);
    searched_at_.resize(scan.size());
    search_margin_.assign(scan.size(), -1.0);  // negative: must search
    neighbours_.stride = kPlaneNeighbours;
    neighbours_.reset(scan.size());
  }
  const Pose lidar = state.lidarPose();
  const double cutoff = config_.max_neighbour_distance;
  // Float distances from the tree: keep a margin of safety below the exact bound.
  constexpr double kRoundingAllowance = 1e-4;
  std::size_t searches = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Vec3 world = lidar.apply(scan[i]);
    if ((world - searched_at_[i]).norm() < search_margin_[i]) continue;  // same neighbours, exactly
    ++searches;
    map.nearest(world.cast<float>(), kPlaneNeighbours + 1, found_, found_distances_,
                static_cast<float>(cutoff));
    const std::size_t n = std::min<std::size_t>(found_.size(), kPlaneNeighbours);
    std::copy_n(found_.begin(), n,
                neighbours_.points.begin() + static_cast<std::ptrdiff_t>(i * kPlaneNeighbours));
    neighbours_.counts[i] = static_cast<std::uint8_t>(n);
    searched_at_[i] = world;
    if (n < static_cast<std::size_t>(kPlaneNeighbours)) {
      planes_[i] = std::nullopt;
      search_margin_[i] = -1.0;  // a point might enter the cut-off: search again next time
      continue;
    }
    const double fifth = std::sqrt(static_cast<double>(found_distances_[kPlaneNeighbours - 1]));
    const double next = found_.size() > static_cast<std::size_t>(kPlaneNeighbours)
                            ? std::sqrt(static_cast<double>(found_distances_[kPlaneNeighbours]))
                            : cutoff;
    search_margin_[i] = 0.5 * (std::min(next, cutoff) - fifth) - kRoundingAllowance;
    planes_[i] = fitPlane(found_.data(), kPlaneNeighbours, config_.max_plane_distance);
  }
  return searches;
}

UpdateReport IteratedUpdate::update(NavigationState& state, StateCovariance& covariance,
                                    const std::vector<Vec3>& scan, const kdtree::IncrementalKdTree& map) {
  UpdateReport report;
  const NavigationState prior = state;
  StateCovariance prior_information = covariance;
  pinInactive(prior_information, config_.estimate_extrinsic);
  prior_information = prior_information.ldlt().solve(StateCovariance::Identity()).eval();

  // The residual gate depends on the point's range only: computed once, not per iteration.
  gates_.resize(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i)
    gates_[i] = config_.max_residual_per_sqrt_range * std::sqrt(scan[i].norm());

  const double inv_r = 1.0 / config_.measurement_variance;
  bool search = true;
  int times_converged = 0;
  StateCovariance system;
  MeasuredMatrix hth;
  for (int iteration = 0; iteration < config_.max_iterations; ++iteration) {
    if (search) {
      report.searches += associate(state, scan, map, report.associations == 0);
      ++report.associations;
    }
    // Residuals and their Jacobians at the current iterate.
    hth.setZero();
    MeasuredVector htz = MeasuredVector::Zero();
    const int residuals = config_.estimate_extrinsic ? accumulate<idx::kMeasuredDim>(state, scan, hth, htz)
                                                     : accumulate<kPoseDim>(state, scan, hth, htz);
    report.iterations = iteration + 1;
    report.residuals = residuals;
    if (residuals < config_.min_residuals) {
      state = prior;
      return report;
    }
    hth *= inv_r;
    htz *= inv_r;

    const ErrorState from_prior = state.boxminus(prior);
    StateCovariance j = StateCovariance::Identity();
    j.block<3, 3>(idx::kAttitude, idx::kAttitude) =
        rightJacobianInverseSO3(from_prior.segment<3>(idx::kAttitude));
    j.block<3, 3>(idx::kLidarRotation, idx::kLidarRotation) =
        rightJacobianInverseSO3(from_prior.segment<3>(idx::kLidarRotation));
    const StateCovariance jt_info = j.transpose() * prior_information;
    system.noalias() = jt_info * j;
    system.topLeftCorner<idx::kMeasuredDim, idx::kMeasuredDim>() += hth;
    ErrorState rhs = -jt_info * from_prior;
    rhs.head<idx::kMeasuredDim>() -= htz;
    pinInactive(system, config_.estimate_extrinsic);
    if (!config_.estimate_extrinsic) rhs.segment<6>(idx::kLidarRotation).setZero();

    const ErrorState dx = system.ldlt().solve(rhs);
    state = state.boxplus(dx);

    const bool converged = dx.cwiseAbs().maxCoeff() < config_.convergence_threshold;
    if (converged) ++times_converged;
    // Search again after converging on the current associations, and before the last
    // iteration if it never converged, so the final solution uses fresh neighbours.
    search = converged || (times_converged == 0 && iteration == config_.max_iterations - 2);
    if (times_converged > 1) break;
  }
  report.applied = true;
  report.converged = times_converged > 0;
  covariance = system.ldlt().solve(StateCovariance::Identity());
  if (!config_.estimate_extrinsic) {
    covariance.block<kStateDim, 6>(0, idx::kLidarRotation).setZero();
    covariance.block<6, kStateDim>(idx::kLidarRotation, 0).setZero();
  }
  covariance = 0.5 * (covariance + covariance.transpose()).eval();
  report.min_position_information = smallestEigenvalue(hth.block<3, 3>(idx::kPosition, idx::kPosition));
  report.min_attitude_information = smallestEigenvalue(hth.block<3, 3>(idx::kAttitude, idx::kAttitude));
  return report;
}

}  // namespace slopenav::lio
