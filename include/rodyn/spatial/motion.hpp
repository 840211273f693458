#pragma once
/// Spatial motion and force vectors, stacked [linear; angular] (DESIGN.md).
/// Ref: [RBDA ch. 2] (Featherstone), reordered linear first as in the lecture.

#include "rodyn/math/skew.hpp"
#include "rodyn/math/transform.hpp"
#include "rodyn/math/types.hpp"

namespace rodyn {

/// Spatial motion (twist) of a body at the origin of a frame F, in F's axes:
///   m = [v; ω],  v = velocity of the point at F's origin, ω = angular velocity.
struct Motion {
  Vector3 v = Vector3::Zero();  ///< linear part
  Vector3 w = Vector3::Zero();  ///< angular part ω

  Motion() = default;
  Motion(const Vector3& v_, const Vector3& w_) : v(v_), w(w_) {}
  explicit Motion(const Vector6& m) : v(m.head<3>()), w(m.tail<3>()) {}
  static Motion Zero() { return Motion(); }

  Vector6 vector() const {
    Vector6 m;
    m << v, w;
    return m;
  }
  Motion operator+(const Motion& o) const { return {v + o.v, w + o.w}; }
  Motion operator-(const Motion& o) const { return {v - o.v, w - o.w}; }
  Motion operator-() const { return {-v, -w}; }
  Motion operator*(double s) const { return {s * v, s * w}; }
  Motion& operator+=(const Motion& o) {
    v += o.v;
    w += o.w;
    return *this;
  }
};

/// Spatial force (wrench) at the origin of a frame F, in F's axes:
///   f = [F; T],  F = force, T = torque about F's origin.
struct Force {
  Vector3 f = Vector3::Zero();  ///< force F
  Vector3 n = Vector3::Zero();  ///< torque T about the origin

  Force() = default;
  Force(const Vector3& f_, const Vector3& n_) : f(f_), n(n_) {}
  explicit Force(const Vector6& x) : f(x.head<3>()), n(x.tail<3>()) {}
  static Force Zero() { return Force(); }

  Vector6 vector() const {
    Vector6 x;
    x << f, n;
    return x;
  }
  Force operator+(const Force& o) const { return {f + o.f, n + o.n}; }
  Force operator-(const Force& o) const { return {f - o.f, n - o.n}; }
  Force operator-() const { return {-f, -n}; }
  Force operator*(double s) const { return {s * f, s * n}; }
  Force& operator+=(const Force& o) {
    f += o.f;
    n += o.n;
    return *this;
  }
  Force& operator-=(const Force& o) {
    f -= o.f;
    n -= o.n;
    return *this;
  }
};

/// Power m·f = vᵀF + ωᵀT.
inline double dot(const Motion& m, const Force& f) { return m.v.dot(f.f) + m.w.dot(f.n); }

/// Motion cross product m₁ ×ₘ m₂ = [ω₁ × v₂ + v₁ × ω₂; ω₁ × ω₂]  (derivative of a motion
/// vector moving with velocity m₁).
inline Motion cross(const Motion& m1, const Motion& m2) {
  return {m1.w.cross(m2.v) + m1.v.cross(m2.w), m1.w.cross(m2.w)};
}

/// Force cross product m ×f f = [ω × F; ω × T + v × F]  (= −(m ×ₘ)ᵀ f).
inline Force cross(const Motion& m, const Force& f) {
  return {m.w.cross(f.f), m.w.cross(f.n) + m.v.cross(f.f)};
}

/// 6×6 matrix of m ×ₘ:  [S(ω) S(v); 0 S(ω)].
Matrix6 motion_cross_matrix(const Motion& m);
/// 6×6 matrix of m ×f:  [S(ω) 0; S(v) S(ω)] = −(m ×ₘ)ᵀ.
Matrix6 force_cross_matrix(const Motion& m);

// ---- SE(3) action on motions and forces ---------------------------------------------------
// For T_AB = (C, r) with r = A_r_AB:
//   A_m = Ad(T_AB) B_m   = [C v + r × (C ω); C ω]
//   A_f = Ad*(T_AB) B_f  = [C F; C T + r × (C F)]     (Ad* = Ad⁻ᵀ, the dual adjoint)

/// A_m = Ad(T_AB) B_m.
inline Motion act(const Transform& T_AB, const Motion& B_m) {
  const Vector3 w = T_AB.C * B_m.w;
  return {T_AB.C * B_m.v + T_AB.r.cross(w), w};
}
/// B_m = Ad(T_AB)⁻¹ A_m = [Cᵀ(v − r × ω); Cᵀ ω].
inline Motion act_inv(const Transform& T_AB, const Motion& A_m) {
  return {T_AB.C.transpose() * (A_m.v - T_AB.r.cross(A_m.w)), T_AB.C.transpose() * A_m.w};
}
/// A_f = Ad*(T_AB) B_f.
inline Force act(const Transform& T_AB, const Force& B_f) {
  const Vector3 f = T_AB.C * B_f.f;
  return {f, T_AB.C * B_f.n + T_AB.r.cross(f)};
}
/// B_f = Ad*(T_AB)⁻¹ A_f = [Cᵀ F; Cᵀ(T − r × F)].
inline Force act_inv(const Transform& T_AB, const Force& A_f) {
  return {T_AB.C.transpose() * A_f.f, T_AB.C.transpose() * (A_f.n - T_AB.r.cross(A_f.f))};
}

/// Adjoint Ad(T_AB) = [C  S(r) C; 0  C] (6×6, acts on motions).
Matrix6 adjoint(const Transform& T_AB);
/// Dual adjoint Ad*(T_AB) = Ad(T_AB)⁻ᵀ = [C 0; S(r) C  C] (6×6, acts on forces).
Matrix6 dual_adjoint(const Transform& T_AB);

}  // namespace rodyn
