#include "rodyn/aerial/allocation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

// Largest s ∈ [0, 1] with lo ≤ base + s·dir ≤ hi componentwise (0 if base is infeasible).
double max_scale(const RotorVector& base, const RotorVector& dir, double lo, double hi) {
  double s = 1.0;
  for (int i = 0; i < base.size(); ++i) {
    if (dir[i] > 0.0) s = std::min(s, (hi - base[i]) / dir[i]);
    else if (dir[i] < 0.0) s = std::min(s, (lo - base[i]) / dir[i]);
  }
  return std::max(0.0, s);
}

bool feasible(const RotorVector& u, double lo, double hi) {
  const double tol = 1e-12 * std::max(1.0, hi);
  return u.minCoeff() >= lo - tol && u.maxCoeff() <= hi + tol;
}

}  // namespace

WrenchMatrix wrench_matrix(const Multirotor& v) {
  WrenchMatrix A(4, v.n);
  for (int i = 0; i < v.n; ++i) {
    const Vector3& r = v.rotor_position[i];
    A(0, i) = v.k_thrust;
    A(1, i) = v.k_thrust * r.y();
    A(2, i) = -v.k_thrust * r.x();
    A(3, i) = v.spin[i] * v.k_drag;
  }
  return A;
}

AllocationMatrix allocation_matrix(const Multirotor& v) {
  const WrenchMatrix A = wrench_matrix(v);
  const Matrix4 AAt = A * A.transpose();
  Eigen::FullPivLU<Matrix4> lu(AAt);
  if (lu.rank() < 4)
    throw DomainError("allocation_matrix: wrench matrix of '" + v.name + "' is rank deficient");
  return A.transpose() * lu.inverse();
}

Vector4 rotor_wrench(const Multirotor& v, const RotorVector& omega) {
  if (omega.size() != v.n)
    throw SizeError("rotor_wrench: omega has size " + std::to_string(omega.size()) +
                    ", expected " + std::to_string(v.n));
  const RotorVector u = omega.cwiseAbs2();
  return wrench_matrix(v) * u;
}

Allocation allocate(const Multirotor& v, const Vector4& wd) {
  if (!wd.allFinite()) throw DomainError("allocate: requested wrench is not finite");
  const AllocationMatrix P = allocation_matrix(v);
  const double lo = v.omega_min * v.omega_min, hi = v.omega_max * v.omega_max;
  Allocation out;
  const double Tmin = v.n * v.k_thrust * lo, Tmax = v.n * v.k_thrust * hi;
  const double T = std::min(Tmax, std::max(Tmin, wd[0]));
  out.thrust_clamped = T != wd[0];
  const RotorVector uT = P.col(0) * T;
  const RotorVector urp = P.col(1) * wd[1] + P.col(2) * wd[2];
  const RotorVector uy = P.col(3) * wd[3];
  RotorVector u = uT + urp + uy;
  if (!feasible(u, lo, hi)) {
    const RotorVector base = uT + urp;
    if (feasible(base, lo, hi)) {
      out.yaw_scale = max_scale(base, uy, lo, hi);
      u = base + out.yaw_scale * uy;
    } else {
      out.yaw_scale = 0.0;
      out.roll_pitch_scale = max_scale(uT, urp, lo, hi);
      u = uT + out.roll_pitch_scale * urp;
    }
  }
  out.saturated = out.thrust_clamped || out.yaw_scale < 1.0 || out.roll_pitch_scale < 1.0;
  u = u.cwiseMax(lo).cwiseMin(hi);
  out.omega = u.cwiseSqrt();
  out.wrench = wrench_matrix(v) * u;
  return out;
}

}  // namespace rodyn
