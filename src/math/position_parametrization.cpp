#include "rodyn/core/format.hpp"
#include "rodyn/math/position_parametrization.hpp"

#include <cmath>
#include <cstdio>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

// Spherical coordinates, physics convention (Ref: [RD: 1.1], corrected):
//   r(χ) = r (sθ cφ, sθ sφ, cθ)                                          (1)
//   E_P = ∂r/∂χ = [sθcφ  r cθcφ  −r sθsφ; sθsφ  r cθsφ  r sθcφ; cθ  −r sθ  0]   (2)
//   E_P = R diag(1, r, r sθ) with orthonormal columns R = [e_r e_θ e_φ], hence
//   E_P⁻¹ = diag(1, 1/r, 1/(r sθ)) Rᵀ                                      (3)
// The notes' block is garbled: r = (r cos θ sin φ, r sin θ cos φ, z) is not a parametrization
// (it mixes θ/φ roles and keeps z), and it prints E_P and E_P⁻¹ as one 6×3 array with wrong
// entries (e.g. (2,3) r cos θ sin φ). Pinned by
// TEST(SphericalCoordinates, NotesBlockIsNotAParametrizationOfPosition) and the FD tests.

namespace rodyn {
namespace {

void finite(const char* what, const Vector3& v) {
  if (!v.allFinite()) check_finite(what, v);
}

}  // namespace

Vector3 position_from_cylindrical(const Vector3& chi) {
  finite("position_from_cylindrical: chi", chi);
  return {chi[0] * std::cos(chi[1]), chi[0] * std::sin(chi[1]), chi[2]};
}

Vector3 cylindrical_from_position(const Vector3& r) {
  finite("cylindrical_from_position: r", r);
  return {std::hypot(r.x(), r.y()), std::atan2(r.y(), r.x()), r.z()};
}

Matrix3 E_P_cylindrical(const Vector3& chi) {
  finite("E_P_cylindrical: chi", chi);
  const double c = std::cos(chi[1]), s = std::sin(chi[1]), rho = chi[0];
  Matrix3 E;
  E << c, -rho * s, 0.0,  //
      s, rho * c, 0.0,    //
      0.0, 0.0, 1.0;
  return E;
}

Matrix3 E_P_cylindrical_inverse(const Vector3& chi, double tol) {
  finite("E_P_cylindrical_inverse: chi", chi);
  const double c = std::cos(chi[1]), s = std::sin(chi[1]), rho = chi[0];
  if (std::abs(rho) <= tol)
    throw DomainError("E_P_cylindrical_inverse: cylindrical coordinates are singular at rho = " +
                      format_number(rho, 9) + " (on the z axis, |rho| <= " + format_number(tol, 9) +
                      ")");
  Matrix3 E;
  E << c, s, 0.0,              //
      -s / rho, c / rho, 0.0,  //
      0.0, 0.0, 1.0;
  return E;
}

Vector3 position_from_spherical(const Vector3& chi) {
  finite("position_from_spherical: chi", chi);
  // (1)
  const double st = std::sin(chi[1]);
  return chi[0] * Vector3(st * std::cos(chi[2]), st * std::sin(chi[2]), std::cos(chi[1]));
}

Vector3 spherical_from_position(const Vector3& r) {
  finite("spherical_from_position: r", r);
  const double rho = std::hypot(r.x(), r.y());
  return {r.norm(), std::atan2(rho, r.z()), std::atan2(r.y(), r.x())};
}

Matrix3 E_P_spherical(const Vector3& chi) {
  finite("E_P_spherical: chi", chi);
  // (2)
  const double r = chi[0];
  const double st = std::sin(chi[1]), ct = std::cos(chi[1]);
  const double sp = std::sin(chi[2]), cp = std::cos(chi[2]);
  Matrix3 E;
  E << st * cp, r * ct * cp, -r * st * sp,  //
      st * sp, r * ct * sp, r * st * cp,    //
      ct, -r * st, 0.0;
  return E;
}

Matrix3 E_P_spherical_inverse(const Vector3& chi, double tol) {
  finite("E_P_spherical_inverse: chi", chi);
  const double r = chi[0];
  const double st = std::sin(chi[1]), ct = std::cos(chi[1]);
  const double sp = std::sin(chi[2]), cp = std::cos(chi[2]);
  if (std::abs(r) <= tol || std::abs(st) <= tol)
    throw DomainError("E_P_spherical_inverse: spherical coordinates are singular at r = " +
                      format_number(r, 9) + ", theta = " + format_number(chi[1], 9) +
                      " (|r| or |sin theta| <= " + format_number(tol, 9) + ": origin or z axis)");
  // (3)
  Matrix3 E;
  E << st * cp, st * sp, ct,              //
      ct * cp / r, ct * sp / r, -st / r,  //
      -sp / (r * st), cp / (r * st), 0.0;
  return E;
}

int parametrization_size(PositionParametrization) { return 3; }

Vector3 parametrize(PositionParametrization p, const Vector3& r) {
  switch (p) {
    case PositionParametrization::Cylindrical: return cylindrical_from_position(r);
    case PositionParametrization::Spherical: return spherical_from_position(r);
    case PositionParametrization::Cartesian: break;
  }
  finite("parametrize: r", r);
  return r;
}

Vector3 position_from_parameters(PositionParametrization p, const Vector3& chi) {
  switch (p) {
    case PositionParametrization::Cylindrical: return position_from_cylindrical(chi);
    case PositionParametrization::Spherical: return position_from_spherical(chi);
    case PositionParametrization::Cartesian: break;
  }
  finite("position_from_parameters: chi", chi);
  return chi;
}

Matrix3 E_P(PositionParametrization p, const Vector3& chi) {
  switch (p) {
    case PositionParametrization::Cylindrical: return E_P_cylindrical(chi);
    case PositionParametrization::Spherical: return E_P_spherical(chi);
    case PositionParametrization::Cartesian: break;
  }
  finite("E_P: chi", chi);
  return Matrix3::Identity();
}

Matrix3 E_P_inverse(PositionParametrization p, const Vector3& chi, double tol) {
  switch (p) {
    case PositionParametrization::Cylindrical: return E_P_cylindrical_inverse(chi, tol);
    case PositionParametrization::Spherical: return E_P_spherical_inverse(chi, tol);
    case PositionParametrization::Cartesian: break;
  }
  finite("E_P_inverse: chi", chi);
  return Matrix3::Identity();
}

std::string to_string(PositionParametrization p) {
  switch (p) {
    case PositionParametrization::Cylindrical: return "cylindrical";
    case PositionParametrization::Spherical: return "spherical";
    case PositionParametrization::Cartesian: break;
  }
  return "cartesian";
}

PositionParametrization position_parametrization_from_string(const std::string& name) {
  for (PositionParametrization p :
       {PositionParametrization::Cartesian, PositionParametrization::Cylindrical,
        PositionParametrization::Spherical})
    if (to_string(p) == name) return p;
  throw NameError("position_parametrization_from_string: unknown position parametrization '" +
                  name + "'; valid: cartesian, cylindrical, spherical");
}

}  // namespace rodyn
