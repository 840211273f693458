#include "rodyn/math/euler.hpp"

#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

// Derivation (one generic code path for the 12 sequences, axis indices 0 = x, 1 = y, 2 = z).
// Sequence (i, j, k): C = C_i(χ1) C_j(χ2) C_k(χ3); ε = +1 when j = i + 1 (mod 3), else −1.
// Tait-Bryan (i, j, k distinct):
//   C(i,k) = ε sin χ2,  √(C(i,i)² + C(i,j)²) = cos χ2 ≥ 0              (1)
//   χ1 = atan2(−ε C(j,k), C(k,k))                                        (2)
// Proper (k = i, m = the third axis):
//   C(i,i) = cos χ2,  √(C(i,j)² + C(i,m)²) = sin χ2 ≥ 0                  (3)
//   χ1 = atan2(C(j,i), −ε C(m,i))                                        (4)
// Then χ3 from the residual C_k(χ3) = C_j(χ2)ᵀ C_i(χ1)ᵀ C                (5)
// Gimbal lock (cos χ2 resp. sin χ2 ≤ kEulerGimbalLockTol): χ3 := 0, χ1 from
//   C_i(χ1) = C C_j(χ2)ᵀ                                                  (6)
// Check against the course notes (ZYX, ZYZ, ZXZ match (1)-(4)). The notes' Cardan XYZ third
// angle "atan2(c12, −c11)" is wrong: C = C_x C_y C_z has c11 = cos χ2 cos χ3 and
// c12 = −cos χ2 sin χ3, so χ3 = atan2(−c12, c11). Pinned by
// TEST(EulerAngles, CardanXyzThirdAngleIsAtan2MinusC12C11NotTheNotesFormula).
// Ref: [RD: 1.2 Euler angles], [Diebel 2006, §5].

namespace rodyn {
namespace {

struct SeqInfo {
  int i, j, k;  // axis indices
  bool proper;
  double eps;  // +1 if j = i + 1 (mod 3)
};

SeqInfo info(EulerSequence seq) {
  Axis a[3];
  euler_axes(seq, a);
  SeqInfo s{static_cast<int>(a[0]), static_cast<int>(a[1]), static_cast<int>(a[2]), false, 1.0};
  s.proper = s.i == s.k;
  s.eps = (s.j == (s.i + 1) % 3) ? 1.0 : -1.0;
  return s;
}

// Angle of an elementary rotation R = C_axis(a): R(v,u) = sin a, R(u,u) = cos a with
// u = axis + 1, v = axis + 2 (mod 3).
double elementary_angle(int axis, const Matrix3& R) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return std::atan2(R(v, u) - R(u, v), R(u, u) + R(v, v));
}

}  // namespace

void euler_axes(EulerSequence seq, Axis axes[3]) {
  static constexpr Axis kTable[12][3] = {
      {Axis::X, Axis::Y, Axis::Z}, {Axis::X, Axis::Z, Axis::Y}, {Axis::Y, Axis::X, Axis::Z},
      {Axis::Y, Axis::Z, Axis::X}, {Axis::Z, Axis::X, Axis::Y}, {Axis::Z, Axis::Y, Axis::X},
      {Axis::X, Axis::Y, Axis::X}, {Axis::X, Axis::Z, Axis::X}, {Axis::Y, Axis::X, Axis::Y},
      {Axis::Y, Axis::Z, Axis::Y}, {Axis::Z, Axis::X, Axis::Z}, {Axis::Z, Axis::Y, Axis::Z}};
  const int n = static_cast<int>(seq);
  if (n < 0 || n >= 12) throw InternalError("euler_axes: invalid EulerSequence value");
  for (int c = 0; c < 3; ++c) axes[c] = kTable[n][c];
}

bool is_proper_euler(EulerSequence seq) { return static_cast<int>(seq) >= 6; }

Matrix3 rotation_from_euler(EulerSequence seq, const Vector3& chi) {
  if (!chi.allFinite()) check_finite("rotation_from_euler: chi", chi);
  Axis a[3];
  euler_axes(seq, a);
  return elementary_rotation(a[0], chi[0]) * elementary_rotation(a[1], chi[1]) *
         elementary_rotation(a[2], chi[2]);
}

Vector3 euler_from_rotation(EulerSequence seq, const Matrix3& C) {
  check_rotation_matrix("euler_from_rotation: C", C);
  const SeqInfo s = info(seq);
  const int i = s.i, j = s.j, k = s.k;
  double chi1 = 0.0, chi2 = 0.0, chi3 = 0.0;
  bool lock = false;
  if (!s.proper) {
    // (1), (2)
    const double c2 = std::hypot(C(i, i), C(i, j));
    chi2 = std::atan2(s.eps * C(i, k), c2);
    lock = c2 <= kEulerGimbalLockTol;
    if (!lock) chi1 = std::atan2(-s.eps * C(j, k), C(k, k));
  } else {
    // (3), (4)
    const int m = 3 - i - j;
    const double s2 = std::hypot(C(i, j), C(i, m));
    chi2 = std::atan2(s2, C(i, i));
    lock = s2 <= kEulerGimbalLockTol;
    if (!lock) chi1 = std::atan2(C(j, i), -s.eps * C(m, i));
  }
  const Matrix3 Cj = elementary_rotation(static_cast<Axis>(j), chi2);
  if (lock) {
    // (6): χ3 = 0, χ1 absorbs the rotation about the locked axis.
    chi1 = elementary_angle(i, C * Cj.transpose());
    chi3 = 0.0;
  } else {
    // (5)
    const Matrix3 R = Cj.transpose() * elementary_rotation(static_cast<Axis>(i), chi1).transpose() *
                      C;
    chi3 = elementary_angle(k, R);
  }
  return {chi1, chi2, chi3};
}

bool is_gimbal_lock(EulerSequence seq, const Vector3& chi, double tol) {
  if (!std::isfinite(chi[1])) return false;
  return is_proper_euler(seq) ? std::abs(std::sin(chi[1])) <= tol
                              : std::abs(std::cos(chi[1])) <= tol;
}

std::string to_string(EulerSequence seq) {
  Axis a[3];
  euler_axes(seq, a);
  std::string name(3, 'X');
  for (int c = 0; c < 3; ++c) name[c] = "XYZ"[static_cast<int>(a[c])];
  return name;
}

EulerSequence euler_sequence_from_string(const std::string& name) {
  for (EulerSequence seq : kAllEulerSequences)
    if (to_string(seq) == name) return seq;
  throw NameError("euler_sequence_from_string: unknown Euler sequence '" + name +
                  "'; valid: XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ");
}

}  // namespace rodyn
