#include "rodyn/math/angle_axis.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "rodyn/math/skew.hpp"

namespace rodyn {

AngleAxis normalize_checked(const AngleAxis& aa, double tol, const char* what) {
  if (!std::isfinite(aa.angle) || !aa.axis.allFinite())
    throw DomainError(std::string(what) + ": non-finite angle or axis");
  const double n = aa.axis.norm();
  if (!(std::abs(n - 1.0) <= tol))
    throw DomainError(std::string(what) + ": axis norm " + std::to_string(n) +
                      " is not 1 within tolerance " + std::to_string(tol));
  return {aa.angle, aa.axis / n};
}

Matrix3 rotation_from_angle_axis(const AngleAxis& aa, double tol) {
  const AngleAxis u = normalize_checked(aa, tol, "rotation_from_angle_axis: aa");
  const Matrix3 S = skew(u.axis);
  return Matrix3::Identity() + std::sin(u.angle) * S + (1.0 - std::cos(u.angle)) * S * S;
}

AngleAxis angle_axis_from_rotation(const Matrix3& C) {
  return angle_axis_from_rotation_vector(log_so3(C));
}

Vector3 rotation_vector_from_angle_axis(const AngleAxis& aa, double tol) {
  const AngleAxis u = normalize_checked(aa, tol, "rotation_vector_from_angle_axis: aa");
  return u.angle * u.axis;
}

AngleAxis angle_axis_from_rotation_vector(const Vector3& phi) {
  if (!phi.allFinite()) check_finite("angle_axis_from_rotation_vector: phi", phi);
  const double t = phi.norm();
  if (t == 0.0) return {0.0, Vector3::UnitX()};
  return {t, phi / t};
}

}  // namespace rodyn
