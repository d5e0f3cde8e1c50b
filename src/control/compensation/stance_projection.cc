#include "control/compensation/stance_projection.h"

#include <algorithm>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "common/rotation.h"

namespace mmc::control {
namespace {

Vec3 LeverArm(const RobotState& s, const Vec3& com_B, int leg) {
  return s.R_WB.transpose() * (s.p_WF[leg] - s.p_WB) - com_B;
}

using StanceMatrix = Eigen::Matrix<double, 3, 3 * kNumLegs>;
using StanceVector = Eigen::Matrix<double, 3 * kNumLegs, 1>;
using StanceSquare = Eigen::Matrix<double, 3 * kNumLegs, 3 * kNumLegs>;

// The pseudo-inverse of a symmetric positive semi-definite 3 x 3 matrix; eigenvalues below
// 1e-9 of the largest count as zero (a single stance foot, feet on a line).
Mat3 PseudoInverse(const Mat3& a) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(a);
  const Vec3 lambda = eig.eigenvalues();
  const double floor = 1e-9 * std::max(lambda.maxCoeff(), 0.0);
  Vec3 inverse = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    if (lambda[k] > floor && lambda[k] > 0.0) inverse[k] = 1.0 / lambda[k];
  }
  return eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

void LeastNetForce(const RobotState& s, const Vec3& com_B, const std::array<bool, kNumLegs>& stance,
                   LegVectors* f_B, bool lateral) {
  StanceMatrix C = StanceMatrix::Zero();  // moment of -f
  StanceMatrix S = StanceMatrix::Zero();  // sum of f
  StanceVector f = StanceVector::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!stance[leg]) continue;
    C.block<3, 3>(0, 3 * leg) = -Skew(LeverArm(s, com_B, leg));
    S.block<3, 3>(0, 3 * leg).setIdentity();
    if (!lateral) {
      C.col(3 * leg + 1).setZero();
      S.col(3 * leg + 1).setZero();
    }
    f.segment<3>(3 * leg) = (*f_B)[leg];
  }
  const StanceSquare P = StanceSquare::Identity() - C.transpose() * PseudoInverse(C * C.transpose()) * C;
  const StanceMatrix SP = S * P;
  const StanceVector correction = SP.transpose() * (PseudoInverse(SP * S.transpose()) * (S * f));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance[leg]) (*f_B)[leg] -= correction.segment<3>(3 * leg);
  }
}

Vec3 StanceMoment(const RobotState& s, const Vec3& com_B, const std::array<bool, kNumLegs>& stance,
                  const LegVectors& f_B) {
  Vec3 m = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance[leg]) m -= LeverArm(s, com_B, leg).cross(f_B[leg]);
  }
  return m;
}

Vec3 StanceForce(const std::array<bool, kNumLegs>& stance, const LegVectors& f_B) {
  Vec3 sum = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance[leg]) sum += f_B[leg];
  }
  return sum;
}

void ProjectStanceMoment(const RobotState& s, const Vec3& com_B, const std::array<bool, kNumLegs>& stance,
                         MomentAxes keep, LegVectors* f_B, bool lateral) {
  // the removed axes: always yaw, and roll or pitch unless kept
  std::array<int, 2> removed{};
  int rows = 0;
  if (keep == MomentAxes::kPitch) removed[rows++] = 0;
  if (keep == MomentAxes::kRoll) removed[rows++] = 1;
  removed[rows++] = 2;
  // C: the moment of -f, M = -[r]x f, per removed axis and stance foot
  Eigen::Matrix<double, 2, 3 * kNumLegs> C = Eigen::Matrix<double, 2, 3 * kNumLegs>::Zero();
  Eigen::Matrix<double, 3 * kNumLegs, 1> f = Eigen::Matrix<double, 3 * kNumLegs, 1>::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!stance[leg]) continue;
    const Mat3 minus_skew = -Skew(LeverArm(s, com_B, leg));
    for (int k = 0; k < rows; ++k) C.block<1, 3>(k, 3 * leg) = minus_skew.row(removed[k]);
    if (!lateral) {
      C.col(3 * leg + 1).setZero();
      (*f_B)[leg].y() = 0.0;
    }
    f.segment<3>(3 * leg) = (*f_B)[leg];
  }
  const auto Cd = C.topRows(rows);
  const Eigen::Matrix2d CCt = (C * C.transpose()).eval();
  const auto gram = CCt.topLeftCorner(rows, rows);
  // no stance foot (or a degenerate stance) leaves nothing to project on
  if (!(gram.determinant() > 1e-12)) return;
  const Eigen::Matrix<double, 3 * kNumLegs, 1> correction =
      Cd.transpose() * gram.ldlt().solve(Cd * f);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (stance[leg]) (*f_B)[leg] -= correction.segment<3>(3 * leg);
  }
}

}  // namespace mmc::control
