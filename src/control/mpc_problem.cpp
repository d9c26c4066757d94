#include "slopenav/control/mpc_problem.hpp"

#include <algorithm>
#include <limits>

namespace slopenav::control {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void RowRelaxation::resize(int horizon_steps, int face_capacity) {
  velocity.assign(static_cast<std::size_t>(3 * horizon_steps), 0.0);
  acceleration.assign(static_cast<std::size_t>(3 * horizon_steps), 0.0);
  corridor.assign(static_cast<std::size_t>(face_capacity * horizon_steps), 0.0);
}

void RowRelaxation::clear() {
  std::fill(velocity.begin(), velocity.end(), 0.0);
  std::fill(acceleration.begin(), acceleration.end(), 0.0);
  std::fill(corridor.begin(), corridor.end(), 0.0);
}

bool RowRelaxation::any() const {
  auto positive = [](double r) { return r > 0.0; };
  return std::any_of(velocity.begin(), velocity.end(), positive) ||
         std::any_of(acceleration.begin(), acceleration.end(), positive) ||
         std::any_of(corridor.begin(), corridor.end(), positive);
}

MpcProblem::MpcProblem(const MpcConfig& config, int face_capacity)
    : config_(config),
      n_steps_(config.horizon_steps),
      capacity_(face_capacity),
      model_(config.horizon_steps, config.step),
      P_(qp::Matrix::Zero(numVariables(), numVariables())),
      A_(qp::Matrix::Zero(numConstraints(), numVariables())),
      q_(qp::Vector::Zero(numVariables())),
      l_(qp::Vector::Constant(numConstraints(), -kInf)),
      u_(qp::Vector::Constant(numConstraints(), kInf)),
      free_p_(n_steps_, 3),
      free_v_(n_steps_, 3),
      free_a_(n_steps_, 3) {
  faces_.reserve(static_cast<std::size_t>(capacity_));
  buildHessian();
  buildBoxRows();
}

void MpcProblem::buildHessian() {
  const int N = n_steps_;
  const Eigen::MatrixXd& Tp = model_.positionFromInputs();
  const Eigen::VectorXd tv = model_.velocityFromInputs().row(N - 1).transpose();
  const Eigen::VectorXd ta = model_.accelerationFromInputs().row(N - 1).transpose();
  // Differences u_{k+1} - u_k, k = 0..N-2.
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(std::max(N - 1, 0), N);
  for (int k = 0; k + 1 < N; ++k) {
    D(k, k) = -1.0;
    D(k, k + 1) = 1.0;
  }
  const MpcWeights& w = config_.weights;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::MatrixXd H =
        w.position[axis] * Tp.transpose() * Tp + w.jerk[axis] * Eigen::MatrixXd::Identity(N, N) +
        w.jerk_change[axis] * D.transpose() * D + w.terminal_velocity[axis] * tv * tv.transpose() +
        w.terminal_acceleration[axis] * ta * ta.transpose();
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j)
        P_(3 * i + axis, 3 * j + axis) = H(i, j) + H(j, i);  // 2 H, exactly symmetric
    }
  }
}

void MpcProblem::buildBoxRows() {
  const int N = n_steps_;
  const Eigen::MatrixXd& Tv = model_.velocityFromInputs();
  const Eigen::MatrixXd& Ta = model_.accelerationFromInputs();
  for (int n = 1; n <= N; ++n) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int k = 0; k < n; ++k) {
        A_(3 * (n - 1) + axis, 3 * k + axis) = Tv(n - 1, k);
        A_(3 * N + 3 * (n - 1) + axis, 3 * k + axis) = Ta(n - 1, k);
      }
    }
  }
  for (int k = 0; k < N; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      const int row = 6 * N + 3 * k + axis;
      A_(row, 3 * k + axis) = 1.0;
      l_[row] = -config_.limits.jerk[axis];
      u_[row] = config_.limits.jerk[axis];
    }
  }
}

bool MpcProblem::setCorridor(const std::vector<msgs::Halfspace>& faces) {
  if (static_cast<int>(faces.size()) > capacity_) return false;
  faces_.assign(faces.begin(), faces.end());
  num_faces_ = static_cast<int>(faces.size());
  const int N = n_steps_;
  const Eigen::MatrixXd& Tp = model_.positionFromInputs();
  A_.bottomRows(capacity_ * N).setZero();
  for (int n = 1; n <= N; ++n) {
    for (int i = 0; i < num_faces_; ++i) {
      const Vec3& c = faces_[static_cast<std::size_t>(i)].normal;
      const int row = corridorRow(n, i);
      for (int k = 0; k < n; ++k) {
        for (int axis = 0; axis < 3; ++axis) A_(row, 3 * k + axis) = c[axis] * Tp(n - 1, k);
      }
    }
  }
  return true;
}

void MpcProblem::setVectors(const KinematicState& x0, const std::vector<Vec3>& references,
                            const RowRelaxation& relaxation) {
  const int N = n_steps_;
  const Eigen::MatrixXd& Tp = model_.positionFromInputs();
  const Eigen::MatrixXd& Tv = model_.velocityFromInputs();
  const Eigen::MatrixXd& Ta = model_.accelerationFromInputs();
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d s0(x0.position[axis], x0.velocity[axis], x0.acceleration[axis]);
    free_p_.col(axis).noalias() = model_.positionFromState() * s0;
    free_v_.col(axis).noalias() = model_.velocityFromState() * s0;
    free_a_.col(axis).noalias() = model_.accelerationFromState() * s0;
  }
  const MpcWeights& w = config_.weights;
  const MpcLimits& lim = config_.limits;
  q_.setZero();
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < N; ++k) {
      double g = 0.0;
      for (int n = k + 1; n <= N; ++n) {
        g += Tp(n - 1, k) * (free_p_(n - 1, axis) - references[static_cast<std::size_t>(n - 1)][axis]);
      }
      g *= w.position[axis];
      g += w.terminal_velocity[axis] * Tv(N - 1, k) * free_v_(N - 1, axis);
      g += w.terminal_acceleration[axis] * Ta(N - 1, k) * free_a_(N - 1, axis);
      q_[3 * k + axis] = 2.0 * g;
    }
  }
  for (int n = 1; n <= N; ++n) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto r = static_cast<std::size_t>(3 * (n - 1) + axis);
      const int v_row = 3 * (n - 1) + axis;
      l_[v_row] = -lim.velocity[axis] - free_v_(n - 1, axis) - relaxation.velocity[r];
      u_[v_row] = lim.velocity[axis] - free_v_(n - 1, axis) + relaxation.velocity[r];
      const int a_row = 3 * N + v_row;
      l_[a_row] = lim.accelerationMin(axis) - free_a_(n - 1, axis) - relaxation.acceleration[r];
      u_[a_row] = lim.accelerationMax(axis) - free_a_(n - 1, axis) + relaxation.acceleration[r];
    }
    for (int i = 0; i < capacity_; ++i) {
      const int row = corridorRow(n, i);
      if (i < num_faces_) {
        const msgs::Halfspace& f = faces_[static_cast<std::size_t>(i)];
        l_[row] = -kInf;
        u_[row] = f.offset - f.normal.dot(free_p_.row(n - 1).transpose()) +
                  relaxation.corridor[static_cast<std::size_t>((n - 1) * capacity_ + i)];
      } else {
        l_[row] = -kInf;
        u_[row] = kInf;
      }
    }
  }
}

double MpcProblem::costConstant(const KinematicState& x0, const std::vector<Vec3>& references) const {
  const int N = n_steps_;
  const MpcWeights& w = config_.weights;
  double constant = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d s0(x0.position[axis], x0.velocity[axis], x0.acceleration[axis]);
    const Eigen::VectorXd fp = model_.positionFromState() * s0;
    for (int n = 0; n < N; ++n) {
      const double e = fp[n] - references[static_cast<std::size_t>(n)][axis];
      constant += w.position[axis] * e * e;
    }
    const double vN = model_.velocityFromState().row(N - 1).dot(s0);
    const double aN = model_.accelerationFromState().row(N - 1).dot(s0);
    constant += w.terminal_velocity[axis] * vN * vN + w.terminal_acceleration[axis] * aN * aN;
  }
  return constant;
}

void MpcProblem::predict(const KinematicState& x0, const qp::Vector& jerks,
                         std::vector<KinematicState>& out) const {
  out[0] = x0;
  for (int k = 0; k < n_steps_; ++k) {
    out[static_cast<std::size_t>(k + 1)] =
        advance(out[static_cast<std::size_t>(k)], jerks.segment<3>(3 * k), config_.step);
  }
}

}  // namespace slopenav::control
