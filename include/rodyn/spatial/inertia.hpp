#pragma once
/// Spatial inertia of a rigid body. Ref: [RBDA 2.13], [RD: 4.2 single rigid body].

#include "rodyn/spatial/motion.hpp"

namespace rodyn {

/// Spatial inertia about the origin O of a frame F, in F's axes, stored as
/// (m, h = m·c, Θ_O) — mass, first moment, rotational inertia about O — which adds directly:
///   I = [m·1  −S(h); S(h)  Θ_O],   Θ_O = Θ_C + m S(c)ᵀ S(c)
/// where c = F_r_OC is the centre of mass and Θ_C the inertia about the CoM (F axes).
class SpatialInertia {
 public:
  SpatialInertia() = default;  ///< massless (all zero)

  /// From mass m, CoM c (in F) and rotational inertia Θ_C about the CoM (F axes).
  static SpatialInertia from_com(double mass, const Vector3& com, const Matrix3& inertia_com);
  static SpatialInertia Zero() { return SpatialInertia(); }

  double mass() const { return m_; }
  /// Centre of mass c = h / m (zero for a massless body).
  Vector3 com() const { return m_ > 0.0 ? Vector3(h_ / m_) : Vector3::Zero(); }
  /// First moment h = m c.
  const Vector3& first_moment() const { return h_; }
  /// Θ_O: rotational inertia about F's origin.
  const Matrix3& inertia_origin() const { return I_; }
  /// Θ_C: rotational inertia about the CoM.
  Matrix3 inertia_com() const;

  /// Momentum I·m = [m v − h × ω; Θ_O ω + h × v].
  Force operator*(const Motion& m) const {
    return {m_ * m.v - h_.cross(m.w), I_ * m.w + h_.cross(m.v)};
  }
  /// Kinetic energy ½ mᵀ I m.
  double kinetic_energy(const Motion& m) const { return 0.5 * dot(m, (*this) * m); }

  SpatialInertia operator+(const SpatialInertia& o) const {
    SpatialInertia s;
    s.m_ = m_ + o.m_;
    s.h_ = h_ + o.h_;
    s.I_ = I_ + o.I_;
    return s;
  }
  SpatialInertia& operator+=(const SpatialInertia& o) {
    m_ += o.m_;
    h_ += o.h_;
    I_ += o.I_;
    return *this;
  }

  /// The same body's inertia in frame A, given T_AB and this inertia in B:
  ///   m' = m, h' = C h + m r, Θ'_O = C Θ_O Cᵀ − S(r)S(C h) − S(C h + m r)S(r)
  SpatialInertia transformed(const Transform& T_AB) const;

  /// Adds inertia I_B of frame B, expressed in frame A (T_AB = pose of B in A), without a
  /// temporary: the composite-inertia step I^c_λ += X_iλᵀ I^c_i X_iλ of the CRBA.
  ///   m += m_B,  h += C h_B + m_B r,
  ///   Θ += C Θ_B Cᵀ + (2 rᵀ(C h_B) + m_B rᵀr) 1 − (C h_B) rᵀ − r (C h_B + m_B r)ᵀ
  /// Only the upper triangle of the added Θ is formed; Θ stays exactly symmetric.
  void add_transformed(const SpatialInertia& I_B, const Transform& T_AB) {
    const Matrix3& C = T_AB.C;
    const Vector3& r = T_AB.r;
    const double m = I_B.m_;
    const Vector3 Ch = C * I_B.h_;
    const Vector3 h = Ch + m * r;
    Matrix3 Th;
    Th.noalias() = C * I_B.I_ * C.transpose();
    Th.noalias() -= Ch * r.transpose() + r * h.transpose();
    const double d = 2.0 * r.dot(Ch) + m * r.squaredNorm();
    m_ += m;
    h_ += h;
    I_(0, 0) += Th(0, 0) + d;
    I_(1, 1) += Th(1, 1) + d;
    I_(2, 2) += Th(2, 2) + d;
    I_(1, 0) = I_(0, 1) += Th(0, 1);
    I_(2, 0) = I_(0, 2) += Th(0, 2);
    I_(2, 1) = I_(1, 2) += Th(1, 2);
  }

  /// 6×6 matrix [m·1 −S(h); S(h) Θ_O].
  Matrix6 matrix() const;

  /// The 10 standard inertial parameters θ = [m, h_x, h_y, h_z, Θxx, Θxy, Θyy, Θxz, Θyz, Θzz]
  /// (Θ about the frame origin), as used by the regressor.
  Eigen::Matrix<double, 10, 1> parameters() const;
  /// Inline: the CRBA's inner loop builds the world-axes composite inertias with it.
  static SpatialInertia from_parameters(const Eigen::Matrix<double, 10, 1>& theta) {
    SpatialInertia s;
    s.m_ = theta[0];
    s.h_ = theta.segment<3>(1);
    s.I_ << theta[4], theta[5], theta[7], theta[5], theta[6], theta[8], theta[7], theta[8],
        theta[9];
    return s;
  }

 private:
  double m_ = 0.0;
  Vector3 h_ = Vector3::Zero();
  Matrix3 I_ = Matrix3::Zero();
};

}  // namespace rodyn
