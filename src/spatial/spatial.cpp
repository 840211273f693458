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
  // Θ'_O = C Θ_O Cᵀ + m S(r)ᵀS(r) + S(r)ᵀ S(Ch) + S(Ch)ᵀ S(r)  (parallel-axis theorem for the
  // shift of origin by r, with the rotated first moment Ch).
  SpatialInertia s;
  s.m_ = m_;
  const Vector3 Ch = T_AB.C * h_;
  s.h_ = Ch + m_ * T_AB.r;
  // with S(a)S(b) = b aᵀ − (aᵀb) 1:
  //   −S(r)S(Ch) − S(Ch)S(r) = 2 (rᵀCh) 1 − Ch rᵀ − r Chᵀ,   −m S(r)² = m (rᵀr 1 − r rᵀ)
  const Vector3& r = T_AB.r;
  const Matrix3 CI = T_AB.C * I_;
  s.I_.noalias() = CI * T_AB.C.transpose();
  s.I_.diagonal().array() += 2.0 * r.dot(Ch) + m_ * r.squaredNorm();
  s.I_.noalias() -= Ch * r.transpose() + r * Ch.transpose() + m_ * r * r.transpose();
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
