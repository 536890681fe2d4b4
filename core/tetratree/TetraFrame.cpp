#include "core/tetratree/TetraFrame.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>

#include <cmath>

namespace fm {

namespace {

/// Flips `axis` so that the cloud's third moment along it is positive; falls back to a fixed
/// LPS rule when the moment is too small to be a property of the shape rather than of rounding.
Vec3 orientBySkewness(std::span<const Vec3> points, const Vec3& apex, Vec3 axis) {
  double m2 = 0, m3 = 0;
  for (const Vec3& p : points) {
    const double t = axis.dot(p - apex);
    m2 += t * t;
    m3 += t * t * t;
  }
  const double n = static_cast<double>(points.size());
  const double sigma = std::sqrt(m2 / n);
  const double relativeSkew = sigma > 0 ? (m3 / n) / (sigma * sigma * sigma) : 0.0;
  if (std::abs(relativeSkew) > 1e-9) return relativeSkew > 0 ? axis : Vec3(-axis);
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  return axis[largest] > 0 ? axis : Vec3(-axis);
}

}  // namespace

Vec3 centroid(std::span<const Vec3> points) {
  if (points.empty()) return Vec3::Zero();
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

TetraFrame principalFrame(std::span<const Vec3> points) {
  TetraFrame frame;
  frame.apex = centroid(points);
  if (points.size() < 2) return frame;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Vec3 d = p - frame.apex;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigen sorts eigenvalues increasingly: column 2 has the largest variance.
  const Vec3 x = orientBySkewness(points, frame.apex, solver.eigenvectors().col(2).normalized());
  const Vec3 y = orientBySkewness(points, frame.apex, solver.eigenvectors().col(1).normalized());
  frame.axes.col(0) = x;
  frame.axes.col(1) = y;
  frame.axes.col(2) = x.cross(y).normalized();
  return frame;
}

TetraFrame scannerFrame(std::span<const Vec3> points, const Eigen::Matrix3d& direction) {
  TetraFrame frame;
  frame.apex = centroid(points);
  // DICOM direction cosines are orthonormal up to rounding; QR removes the rounding and keeps
  // each axis' direction (the signs of R's diagonal are folded back into Q).
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr(direction);
  Eigen::Matrix3d q = qr.householderQ();
  const Eigen::Matrix3d r = qr.matrixQR().triangularView<Eigen::Upper>();
  for (int i = 0; i < 3; ++i) {
    if (r(i, i) < 0) q.col(i) = -q.col(i);
  }
  frame.axes = q;
  return frame;
}

}  // namespace fm
