#include "rodyn/spatial/inertia.hpp"
#include "rodyn/spatial/motion.hpp"

namespace rodyn {

Matrix6 motion_cross_matrix(const Motion& m) {
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = skew(m.w);
  X.topRightCorner<3, 3>() = skew(m.v);
  X.bottomRightCorner<3, 3>() = skew(m.w);
  return X;
}

Matrix6 force_cross_matrix(const Motion& m) { return -motion_cross_matrix(m).transpose(); }

Matrix6 adjoint(const Transform& T_AB) {
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = T_AB.C;
  X.topRightCorner<3, 3>() = skew(T_AB.r) * T_AB.C;
  X.bottomRightCorner<3, 3>() = T_AB.C;
  return X;
}

Matrix6 dual_adjoint(const Transform& T_AB) {
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = T_AB.C;
  X.bottomLeftCorner<3, 3>() = skew(T_AB.r) * T_AB.C;
  X.bottomRightCorner<3, 3>() = T_AB.C;
  return X;
}

SpatialInertia SpatialInertia::from_com(double mass, const Vector3& com,
                                        const Matrix3& inertia_com) {
  SpatialInertia s;
  s.m_ = mass;
  s.h_ = mass * com;
  const Matrix3 Sc = skew(com);
  s.I_ = inertia_com + mass * Sc.transpose() * Sc;
  return s;
}

Matrix3 SpatialInertia::inertia_com() const {
  if (m_ <= 0.0) return I_;
  const Matrix3 Sh = skew(h_);
  return I_ - (Sh.transpose() * Sh) / m_;
}

SpatialInertia SpatialInertia::transformed(const Transform& T_AB) const {
  // the parallel-axis formula of add_transformed, added to zero
  SpatialInertia s;
  s.add_transformed(*this, T_AB);
  return s;
}

Matrix6 SpatialInertia::matrix() const {
  Matrix6 M;
  M.topLeftCorner<3, 3>() = m_ * Matrix3::Identity();
  M.topRightCorner<3, 3>() = -skew(h_);
  M.bottomLeftCorner<3, 3>() = skew(h_);
  M.bottomRightCorner<3, 3>() = I_;
  return M;
}

Eigen::Matrix<double, 10, 1> SpatialInertia::parameters() const {
  Eigen::Matrix<double, 10, 1> p;
  p << m_, h_.x(), h_.y(), h_.z(), I_(0, 0), I_(0, 1), I_(1, 1), I_(0, 2), I_(1, 2), I_(2, 2);
  return p;
}


}  // namespace rodyn
