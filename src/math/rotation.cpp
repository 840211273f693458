#include "rodyn/math/rotation.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {

Matrix3 C_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 C;
  C << 1.0, 0.0, 0.0,  //
      0.0, c, -s,      //
      0.0, s, c;
  return C;
}

Matrix3 C_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 C;
  C << c, 0.0, s,     //
      0.0, 1.0, 0.0,  //
      -s, 0.0, c;
  return C;
}

Matrix3 C_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 C;
  C << c, -s, 0.0,  //
      s, c, 0.0,    //
      0.0, 0.0, 1.0;
  return C;
}

Matrix3 elementary_rotation(Axis axis, double a) {
  switch (axis) {
    case Axis::X: return C_x(a);
    case Axis::Y: return C_y(a);
    case Axis::Z: return C_z(a);
  }
  throw InternalError("elementary_rotation: invalid Axis value");
}

bool is_rotation_matrix(const Matrix3& C, double tol) {
  if (!C.allFinite()) return false;
  const double orth = (C.transpose() * C - Matrix3::Identity()).cwiseAbs().maxCoeff();
  return orth <= tol && std::abs(C.determinant() - 1.0) <= tol;
}

void check_rotation_matrix(const char* what, const Matrix3& C, double tol) {
  if (!C.allFinite()) check_finite(what, C);
  const double orth = (C.transpose() * C - Matrix3::Identity()).cwiseAbs().maxCoeff();
  const double det = C.determinant();
  if (orth > tol || std::abs(det - 1.0) > tol)
    throw DomainError(std::string(what) + ": not a rotation matrix (max |CᵀC − I| = " +
                      std::to_string(orth) + ", det = " + std::to_string(det) + ", tolerance " +
                      std::to_string(tol) + ")");
}

Matrix3 project_to_rotation(const Matrix3& M) {
  check_finite("project_to_rotation: M", M);
  const Eigen::JacobiSVD<Matrix3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector3 sigma = svd.singularValues();  // descending, ≥ 0
  // Rank < 2: the nearest rotation is not unique (any rotation about the remaining direction).
  if (!(sigma[1] > 1e-12 * std::max(1.0, sigma[0])))
    throw DomainError("project_to_rotation: M has rank < 2 (singular values " +
                      std::to_string(sigma[0]) + ", " + std::to_string(sigma[1]) + ", " +
                      std::to_string(sigma[2]) + "); the nearest rotation is not unique");
  const Matrix3 U = svd.matrixU(), V = svd.matrixV();
  Vector3 d(1.0, 1.0, (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  return U * d.asDiagonal() * V.transpose();
}

}  // namespace rodyn
