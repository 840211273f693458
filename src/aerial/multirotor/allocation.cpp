#include "rodyn/aerial/multirotor/allocation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>

#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

// Largest s ∈ [0, 1] with lo ≤ base + s·dir ≤ hi componentwise (0 if base is infeasible).
double max_scale(const RotorVector& base, const RotorVector& dir, const RotorVector& lo,
                 const RotorVector& hi) {
  double s = 1.0;
  for (int i = 0; i < base.size(); ++i) {
    if (dir[i] > 0.0) s = std::min(s, (hi[i] - base[i]) / dir[i]);
    else if (dir[i] < 0.0) s = std::min(s, (lo[i] - base[i]) / dir[i]);
  }
  return std::max(0.0, s);
}

bool feasible(const RotorVector& u, const RotorVector& lo, const RotorVector& hi) {
  const double tol = 1e-12 * std::max(1.0, hi.maxCoeff());
  return (u - lo).minCoeff() >= -tol && (hi - u).minCoeff() >= -tol;
}

}  // namespace

WrenchMatrix wrench_matrix(const Multirotor& v) {
  WrenchMatrix A(4, v.n);
  for (int i = 0; i < v.n; ++i) {
    const Vector3& r = v.rotor_position[i];
    const double b = v.efficiency[i] * v.k_thrust, d = v.efficiency[i] * v.k_drag;
    A(0, i) = b;
    A(1, i) = b * r.y();
    A(2, i) = -b * r.x();
    A(3, i) = v.spin[i] * d;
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
    throw SizeError("rotor_wrench: omega has size " + std::to_string(omega.size()) + ", expected " +
                    std::to_string(v.n));
  const RotorVector u = omega.cwiseAbs2();
  return wrench_matrix(v) * u;
}

namespace {

// Cascaded generalized inverse (redistributed pseudo-inverse) for the first K rows of
// w = A u (K = 4: the whole wrench; K = 3: thrust, roll, pitch with yaw left free) within
// lo ≤ u ≤ hi: solve u = A_F⁺ (w − A u_fixed) on the free rotors F, fix every rotor outside
// its bounds at the bound it crossed, repeat while A_F keeps rank K. On success u is feasible
// and exact in those rows, and P (n×4, zero rows for fixed rotors, zero columns beyond K) is
// the pseudo-inverse of the final free set, so u + P δw stays exact for changes δw of the
// first K components (until another bound is hit).
template <int K>
bool cascaded_inverse(const WrenchMatrix& A, const Vector4& w, const RotorVector& lo,
                      const RotorVector& hi, RotorVector& u, AllocationMatrix& P) {
  using MatK = Eigen::Matrix<double, K, K>;
  const int n = static_cast<int>(A.cols());
  u.setZero(n);
  P.setZero(n, 4);
  RotorVector fixed_u = RotorVector::Zero(n);
  std::array<bool, kMaxRotors> fixed{};
  for (int i = 0; i < n; ++i) fixed[i] = !(hi[i] > 0.0);  // lost rotors: u = 0
  for (int iter = 0; iter <= n; ++iter) {
    Eigen::Matrix<double, K, Eigen::Dynamic, 0, K, kMaxRotors> Af = A.template topRows<K>();
    for (int i = 0; i < n; ++i)
      if (fixed[i]) Af.col(i).setZero();
    const MatK AAt = Af * Af.transpose();
    Eigen::FullPivLU<MatK> lu(AAt);
    if (lu.rank() < K) return false;
    P.leftCols(K) = Af.transpose() * lu.inverse();
    u = fixed_u + P.leftCols(K) * (w.template head<K>() - A.template topRows<K>() * fixed_u);
    bool violated = false;
    for (int i = 0; i < n; ++i) {
      if (fixed[i]) continue;
      if (u[i] < lo[i] || u[i] > hi[i]) {
        fixed[i] = true;
        fixed_u[i] = u[i] < lo[i] ? lo[i] : hi[i];
        violated = true;
      }
    }
    if (!violated) return feasible(u, lo, hi);
  }
  return false;
}

}  // namespace

Allocation allocate(const Multirotor& v, const Vector4& wd) {
  if (!wd.allFinite()) throw DomainError("allocate: requested wrench is not finite");
  const WrenchMatrix A = wrench_matrix(v);
  // Bounds on u_i = ω_i²; a lost rotor (η_i = 0) has no column in A and is held at u_i = 0.
  RotorVector lo(v.n), hi(v.n);
  double eta_sum = 0.0;
  for (int i = 0; i < v.n; ++i) {
    const bool alive = v.efficiency[i] > 0.0;
    lo[i] = alive ? v.omega_min * v.omega_min : 0.0;
    hi[i] = alive ? v.omega_max * v.omega_max : 0.0;
    eta_sum += v.efficiency[i];
  }
  if (!(eta_sum > 0.0)) throw DomainError("allocate: every rotor of '" + v.name + "' is lost");
  Allocation out;
  const double Tmin = eta_sum * v.k_thrust * v.omega_min * v.omega_min;
  const double Tmax = eta_sum * v.k_thrust * v.omega_max * v.omega_max;
  const double T = std::min(Tmax, std::max(Tmin, wd[0]));
  out.thrust_clamped = T != wd[0];
  const Vector4 w_full(T, wd[1], wd[2], wd[3]);
  const Vector4 w_tilt(T, wd[1], wd[2], 0.0);
  const Vector4 w_yaw(0.0, 0.0, 0.0, wd[3]);
  const Vector4 w_thrust(T, 0.0, 0.0, 0.0);
  const Vector4 w_rp(0.0, wd[1], wd[2], 0.0);
  RotorVector u(v.n), base(v.n);
  AllocationMatrix P(v.n, 4);
  if (!cascaded_inverse<4>(A, w_full, lo, hi, u, P)) {
    if (cascaded_inverse<4>(A, w_tilt, lo, hi, base, P)) {
      // (T, M_x, M_y) with zero yaw is feasible: keep it, add yaw as far as the bounds allow
      const RotorVector dir = P * w_yaw;
      out.yaw_scale = max_scale(base, dir, lo, hi);
      u = base + out.yaw_scale * dir;
    } else if (cascaded_inverse<3>(A, w_tilt, lo, hi, u, P)) {
      out.yaw_scale = 0.0;  // yaw left free: (T, M_x, M_y) exact, M_z whatever results
    } else {
      out.yaw_scale = 0.0;
      if (cascaded_inverse<3>(A, w_thrust, lo, hi, base, P)) {
        const RotorVector dir = P * w_rp;  // roll/pitch scaled together (tilt direction kept)
        out.roll_pitch_scale = max_scale(base, dir, lo, hi);
        u = base + out.roll_pitch_scale * dir;
      } else {  // not even level thrust is feasible: the nearest rotor speeds
        out.roll_pitch_scale = 0.0;
        u = base;
      }
    }
  }
  out.saturated = out.thrust_clamped || out.yaw_scale < 1.0 || out.roll_pitch_scale < 1.0;
  u = u.cwiseMax(lo).cwiseMin(hi);  // rounding only (lost rotors: 0)
  out.omega = u.cwiseSqrt();
  out.wrench = A * u;
  return out;
}

}  // namespace rodyn
