#include "rodyn/math/rotation_vector.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/skew.hpp"

// Coefficients of the SO(3) series, with their Taylor expansions for small θ where the closed
// forms cancel (Ref: [Barfoot 2017, §7.1], [Sola 2018, App. B]):
//   a(θ) = sin θ / θ              = 1 − θ²/6 + θ⁴/120 − θ⁶/5040
//   b(θ) = (1 − cos θ)/θ²         = 2 sin²(θ/2)/θ²  (no cancellation)
//   c(θ) = (θ − sin θ)/θ³         = 1/6 − θ²/120 + θ⁴/5040 − θ⁶/362880
//   d(θ) = 1/θ² − (1 + cos θ)/(2θ sin θ) = 1/θ² − cot(θ/2)/(2θ)
//                                 = 1/12 + θ²/720 + θ⁴/30240 + θ⁶/1209600
// The series are used for θ < 1e-2 (θ < 1e-4 for a, b); the first omitted terms are < 3e-24.

namespace rodyn {
namespace {


double coef_a(double t) {
  if (t < 1e-4) return 1.0 - t * t / 6.0;
  return std::sin(t) / t;
}

double coef_b(double t) {
  if (t < 1e-4) return 0.5 - t * t / 24.0;
  const double s = std::sin(0.5 * t) / t;
  return 2.0 * s * s;
}

double coef_c(double t) {
  const double t2 = t * t;
  if (t < 1e-2) return 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0;
  return (t - std::sin(t)) / (t2 * t);
}

double coef_d(double t) {
  const double t2 = t * t;
  if (t < 1e-2) return 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0;
  return 1.0 / t2 - 1.0 / (2.0 * t * std::tan(0.5 * t));
}

void check_not_2pi_k(const char* what, double theta, double tol) {
  const double k = std::round(theta / (2.0 * kPi));
  if (k >= 1.0 && std::abs(theta - 2.0 * kPi * k) <= tol)
    throw DomainError(std::string(what) + ": singular at |phi| = " + std::to_string(theta) +
                      " = 2*pi*" + std::to_string(static_cast<int>(k)) +
                      " (the SO(3) Jacobian is not invertible at |phi| = 2*pi*k)");
}

}  // namespace

Matrix3 exp_so3(const Vector3& phi) {
  if (!phi.allFinite()) check_finite("exp_so3: phi", phi);
  const double t = phi.norm();
  const Matrix3 S = skew(phi);
  return Matrix3::Identity() + coef_a(t) * S + coef_b(t) * S * S;
}

Vector3 log_so3(const Matrix3& C) {
  check_rotation_matrix("log_so3: C", C);
  // θ = 2 atan2(‖ξ̌‖, ξ₀) from the Shepperd quaternion (ξ₀ ≥ 0): exact near 0 and near π,
  // where acos of the trace and the division by sin θ both lose all precision.
  const Quaternion xi = Quaternion::from_rotation_matrix(C);
  const Vector3 v = xi.vec();
  const double s = v.norm();
  if (s < 1e-10) return (2.0 / xi.w()) * v;  // θ/s → 2/ξ₀ (error O(s²) < 1e-20)
  return (2.0 * std::atan2(s, xi.w()) / s) * v;
}

Matrix3 J_r_so3(const Vector3& phi) {
  if (!phi.allFinite()) check_finite("J_r_so3: phi", phi);
  const double t = phi.norm();
  const Matrix3 S = skew(phi);
  return Matrix3::Identity() - coef_b(t) * S + coef_c(t) * S * S;
}

Matrix3 J_l_so3(const Vector3& phi) {
  if (!phi.allFinite()) check_finite("J_l_so3: phi", phi);
  const double t = phi.norm();
  const Matrix3 S = skew(phi);
  return Matrix3::Identity() + coef_b(t) * S + coef_c(t) * S * S;
}

Matrix3 J_r_so3_inverse(const Vector3& phi, double tol) {
  if (!phi.allFinite()) check_finite("J_r_so3_inverse: phi", phi);
  const double t = phi.norm();
  check_not_2pi_k("J_r_so3_inverse", t, tol);
  const Matrix3 S = skew(phi);
  return Matrix3::Identity() + 0.5 * S + coef_d(t) * S * S;
}

Matrix3 J_l_so3_inverse(const Vector3& phi, double tol) {
  if (!phi.allFinite()) check_finite("J_l_so3_inverse: phi", phi);
  const double t = phi.norm();
  check_not_2pi_k("J_l_so3_inverse", t, tol);
  const Matrix3 S = skew(phi);
  return Matrix3::Identity() - 0.5 * S + coef_d(t) * S * S;
}

}  // namespace rodyn
