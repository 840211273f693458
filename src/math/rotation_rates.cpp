#include "rodyn/core/format.hpp"
#include "rodyn/math/rotation_rates.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/rotation_vector.hpp"
#include "rodyn/math/skew.hpp"

// Euler-angle rates (Ref: [RD: 1.3], [Diebel 2006, §5]). For C = C_1(χ1) C_2(χ2) C_3(χ3),
//   Ċ Cᵀ = S(e_1) χ̇1 + C_1 S(e_2) C_1ᵀ χ̇2 + C_1 C_2 S(e_3) (C_1 C_2)ᵀ χ̇3,
// and C S(a) Cᵀ = S(C a), so
//   I_ω = e_1 χ̇1 + C_1 e_2 χ̇2 + C_1 C_2 e_3 χ̇3,   B_ω = Cᵀ I_ω              (1)
// Course-notes check (ZYX body rates, "J_r" with χ̇ ordered (φ̇, θ̇, ψ̇)): (1) gives
//   J_r = [1 0 −sθ; 0 cφ sφcθ; 0 −sφ cφcθ]; the notes print sφcθ at (3,3) (typo), write
//   ω_roll = (ψ̇, 0, 0) for (φ̇, 0, 0) and C_2E for C_2B in ω_yaw.

namespace rodyn {
namespace {

Vector3 unit(Axis a) { return Vector3::Unit(static_cast<int>(a)); }

EulerSequence euler_of(RotationParametrization p) {
  EulerSequence s = EulerSequence::ZYX;
  if (!is_euler(p, &s)) throw InternalError("euler_of: not an Euler parametrization");
  return s;
}

}  // namespace

Matrix3 E_R_euler(EulerSequence seq, const Vector3& chi, ReferenceFrame frame) {
  if (!chi.allFinite()) check_finite("E_R_euler: chi", chi);
  Axis a[3];
  euler_axes(seq, a);
  const Matrix3 C1 = elementary_rotation(a[0], chi[0]);
  const Matrix3 C2 = elementary_rotation(a[1], chi[1]);
  const Matrix3 C3 = elementary_rotation(a[2], chi[2]);
  Matrix3 E;
  if (frame == ReferenceFrame::World) {
    // (1) inertial
    E.col(0) = unit(a[0]);
    E.col(1) = C1 * unit(a[1]);
    E.col(2) = C1 * (C2 * unit(a[2]));
  } else {
    // (1) body: B_ω = (C_2 C_3)ᵀ e_1 χ̇1 + C_3ᵀ e_2 χ̇2 + e_3 χ̇3
    E.col(0) = C3.transpose() * (C2.transpose() * unit(a[0]));
    E.col(1) = C3.transpose() * unit(a[1]);
    E.col(2) = unit(a[2]);
  }
  return E;
}

Matrix3 E_R_euler_inverse(EulerSequence seq, const Vector3& chi, ReferenceFrame frame, double tol) {
  if (!chi.allFinite()) check_finite("E_R_euler_inverse: chi", chi);
  if (is_gimbal_lock(seq, chi, tol)) {
    const bool proper = is_proper_euler(seq);
    throw DomainError("E_R_euler_inverse: Euler " + to_string(seq) +
                      " angles are singular (gimbal lock) at chi2 = " + format_number(chi[1], 9) +
                      " (|" + (proper ? "sin" : "cos") + " chi2| = " +
                      format_number(proper ? std::abs(std::sin(chi[1]))
                                           : std::abs(std::cos(chi[1])),
                                    9) +
                      " <= " + format_number(tol, 9) + "); test is_gimbal_lock first");
  }
  return E_R_euler(seq, chi, frame).inverse();
}

Matrix3 E_R_rotation_vector(const Vector3& phi, ReferenceFrame frame) {
  return frame == ReferenceFrame::World ? J_l_so3(phi) : J_r_so3(phi);
}

Matrix3 E_R_rotation_vector_inverse(const Vector3& phi, ReferenceFrame frame, double tol) {
  return frame == ReferenceFrame::World ? J_l_so3_inverse(phi, tol) : J_r_so3_inverse(phi, tol);
}

Matrix34 E_R_quaternion(const Quaternion& xi, ReferenceFrame frame) {
  const Quaternion u = normalize_checked(xi, 1e-6, "E_R_quaternion: xi");
  const Matrix4 M = frame == ReferenceFrame::Body ? quat_left_matrix(u) : quat_right_matrix(u);
  return 2.0 * M.transpose().bottomRows<3>();
}

Matrix43 E_R_quaternion_inverse(const Quaternion& xi, ReferenceFrame frame) {
  const Quaternion u = normalize_checked(xi, 1e-6, "E_R_quaternion_inverse: xi");
  const Matrix4 M = frame == ReferenceFrame::Body ? quat_left_matrix(u) : quat_right_matrix(u);
  return 0.5 * M.rightCols<3>();
}

Matrix34 E_R_angle_axis(const AngleAxis& aa, ReferenceFrame frame) {
  const AngleAxis u = normalize_checked(aa, 1e-6, "E_R_angle_axis: aa");
  const double sgn = frame == ReferenceFrame::World ? 1.0 : -1.0;
  Matrix34 E;
  E.col(0) = u.axis;
  E.rightCols<3>() = std::sin(u.angle) * Matrix3::Identity() +
                     sgn * (1.0 - std::cos(u.angle)) * skew(u.axis);
  return E;
}

Matrix43 E_R_angle_axis_inverse(const AngleAxis& aa, ReferenceFrame frame, double tol) {
  const AngleAxis u = normalize_checked(aa, 1e-6, "E_R_angle_axis_inverse: aa");
  const double sh = std::sin(0.5 * u.angle);
  if (std::abs(sh) <= tol)
    throw DomainError("E_R_angle_axis_inverse: angle-axis is singular at theta = " +
                      format_number(u.angle, 9) + " (|sin(theta/2)| = " +
                      format_number(std::abs(sh), 9) + " <= " + format_number(tol, 9) +
                      "; the axis rate is undetermined at theta = 2*pi*k)");
  const double sgn = frame == ReferenceFrame::World ? 1.0 : -1.0;
  const Vector3& n = u.axis;
  const double den = 4.0 * sh * sh;  // 2 (1 − cos θ)
  Matrix43 Einv;
  Einv.row(0) = n.transpose();
  Einv.bottomRows<3>() = (std::sin(u.angle) * (Matrix3::Identity() - n * n.transpose()) -
                          sgn * (1.0 - std::cos(u.angle)) * skew(n)) /
                         den;
  return Einv;
}

// ---- uniform interface -------------------------------------------------------------------

bool is_euler(RotationParametrization p, EulerSequence* seq) {
  const int k = static_cast<int>(p);
  if (k < 0 || k >= 12) return false;
  if (seq) *seq = kAllEulerSequences[k];
  return true;
}

int parametrization_size(RotationParametrization p) {
  return p == RotationParametrization::Quaternion ? 4 : 3;
}

Eigen::VectorXd parametrize(RotationParametrization p, const Matrix3& C) {
  if (is_euler(p)) return euler_from_rotation(euler_of(p), C);
  if (p == RotationParametrization::RotationVector) return log_so3(C);
  check_rotation_matrix("parametrize: C", C);
  return Quaternion::from_rotation_matrix(C).wxyz();
}

namespace {

void check_chi(const char* what, RotationParametrization p,
               const Eigen::Ref<const Eigen::VectorXd>& chi) {
  check_vector(what, chi, parametrization_size(p));
}

Quaternion quat_of(const char* what, const Eigen::Ref<const Eigen::VectorXd>& chi) {
  return normalize_checked(Quaternion(chi[0], chi[1], chi[2], chi[3]), 1e-6, what);
}

}  // namespace

Matrix3 rotation_from_parameters(RotationParametrization p,
                                 const Eigen::Ref<const Eigen::VectorXd>& chi) {
  check_chi("rotation_from_parameters: chi", p, chi);
  if (is_euler(p)) return rotation_from_euler(euler_of(p), chi.head<3>());
  if (p == RotationParametrization::RotationVector) return exp_so3(chi.head<3>());
  return quat_of("rotation_from_parameters: chi", chi).rotation_matrix();
}

Eigen::MatrixXd E_R(RotationParametrization p, const Eigen::Ref<const Eigen::VectorXd>& chi,
                    ReferenceFrame f) {
  check_chi("E_R: chi", p, chi);
  if (is_euler(p)) return E_R_euler(euler_of(p), chi.head<3>(), f);
  if (p == RotationParametrization::RotationVector) return E_R_rotation_vector(chi.head<3>(), f);
  return E_R_quaternion(quat_of("E_R: chi", chi), f);
}

Eigen::MatrixXd E_R_inverse(RotationParametrization p, const Eigen::Ref<const Eigen::VectorXd>& chi,
                            ReferenceFrame f) {
  check_chi("E_R_inverse: chi", p, chi);
  if (is_euler(p)) return E_R_euler_inverse(euler_of(p), chi.head<3>(), f);
  if (p == RotationParametrization::RotationVector)
    return E_R_rotation_vector_inverse(chi.head<3>(), f);
  return E_R_quaternion_inverse(quat_of("E_R_inverse: chi", chi), f);
}

std::string to_string(RotationParametrization p) {
  EulerSequence s = EulerSequence::ZYX;
  if (is_euler(p, &s)) return to_string(s);
  return p == RotationParametrization::RotationVector ? "rotation_vector" : "quaternion";
}

RotationParametrization rotation_parametrization_from_string(const std::string& name) {
  for (RotationParametrization p : kAllRotationParametrizations) {
    const std::string n = to_string(p);
    if (n == name || (is_euler(p) && "Euler" + n == name)) return p;
  }
  throw NameError("rotation_parametrization_from_string: unknown rotation parametrization '" +
                  name +
                  "'; valid: XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ, "
                  "rotation_vector, quaternion");
}

}  // namespace rodyn
