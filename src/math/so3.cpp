#include "rodyn/math/so3.hpp"

#include "rodyn/math/rotation.hpp"
#include "rodyn/math/rotation_vector.hpp"

namespace rodyn {

Matrix3 boxplus(const Matrix3& C, const Vector3& phi) {
  check_rotation_matrix("boxplus: C", C);
  return exp_so3(phi) * C;
}

Vector3 boxminus(const Matrix3& C_star, const Matrix3& C) {
  check_rotation_matrix("boxminus: C_star", C_star);
  check_rotation_matrix("boxminus: C", C);
  return log_so3(C_star * C.transpose());
}

Matrix3 boxplus_body(const Matrix3& C, const Vector3& phi) {
  check_rotation_matrix("boxplus_body: C", C);
  return C * exp_so3(phi);
}

Vector3 boxminus_body(const Matrix3& C_star, const Matrix3& C) {
  check_rotation_matrix("boxminus_body: C_star", C_star);
  check_rotation_matrix("boxminus_body: C", C);
  return log_so3(C.transpose() * C_star);
}

Quaternion boxplus(const Quaternion& xi, const Vector3& phi) {
  return quat_exp(phi) * normalize_checked(xi, 1e-6, "boxplus: xi");
}

Vector3 boxminus(const Quaternion& xi_star, const Quaternion& xi) {
  const Quaternion a = normalize_checked(xi_star, 1e-6, "boxminus: xi_star");
  const Quaternion b = normalize_checked(xi, 1e-6, "boxminus: xi");
  return quat_log(a * b.conjugate());
}

Quaternion boxplus_body(const Quaternion& xi, const Vector3& phi) {
  return normalize_checked(xi, 1e-6, "boxplus_body: xi") * quat_exp(phi);
}

Vector3 boxminus_body(const Quaternion& xi_star, const Quaternion& xi) {
  const Quaternion a = normalize_checked(xi_star, 1e-6, "boxminus_body: xi_star");
  const Quaternion b = normalize_checked(xi, 1e-6, "boxminus_body: xi");
  return quat_log(b.conjugate() * a);
}

}  // namespace rodyn
