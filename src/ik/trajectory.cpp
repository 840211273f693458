// Joint-space polynomial trajectories and task-space paths (include/rodyn/ik/trajectory.hpp).
//   segment k on [t_k, t_k + h]:  q(τ) = Σⱼ c_j τʲ (j = 0…5), τ = t − t_k
//   cubic   (q0, v0 → q1, v1):      c2 = (3Δ − (2v0 + v1)h)/h²,  c3 = (−2Δ + (v0 + v1)h)/h³
//   quintic (q0, v0, a0 → q1, v1, a1), Δ = q1 − q0:
//     c3 = (20Δ − (8v1 + 12v0)h − (3a0 − a1)h²)/(2h³)
//     c4 = (−30Δ + (14v1 + 16v0)h + (3a0 − 2a1)h²)/(2h⁴)
//     c5 = (12Δ − 6(v1 + v0)h + (a1 − a0)h²)/(2h⁵)
//   clamped cubic spline (continuity of q̈ at knot k, h_{k−1}, h_k the adjacent durations):
//     h_k v_{k−1} + 2(h_{k−1} + h_k) v_k + h_{k−1} v_{k+1} = 3(h_{k−1}² Δ_k + h_k² Δ_{k−1})/(h_{k−1} h_k)
// Ref: [Siciliano 2009, 4.2], [Biagiotti & Melchiorri 2008, 2.1, 3.2, 4.4].

#include "rodyn/ik/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/rotation_vector.hpp"

namespace rodyn {
namespace {


void check_duration(const char* what, double T) {
  if (!std::isfinite(T) || !(T > 0.0))
    throw DomainError(std::string(what) + ": expected a finite duration > 0, got " +
                      std::to_string(T));
}

Eigen::VectorXd or_zero(const char* what, const Eigen::VectorXd& v, Eigen::Index n) {
  if (v.size() == 0) return Eigen::VectorXd::Zero(n);
  check_vector(what, v, n);
  return v;
}

/// n×6 coefficients of the quintic through (q0, v0, a0) at τ = 0 and (q1, v1, a1) at τ = h.
Eigen::MatrixXd quintic_coeffs(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                               const Eigen::VectorXd& a0, const Eigen::VectorXd& q1,
                               const Eigen::VectorXd& v1, const Eigen::VectorXd& a1, double h) {
  const Eigen::VectorXd d = q1 - q0;
  Eigen::MatrixXd c(q0.size(), 6);
  const double h2 = h * h, h3 = h2 * h, h4 = h3 * h, h5 = h4 * h;
  c.col(0) = q0;
  c.col(1) = v0;
  c.col(2) = 0.5 * a0;
  c.col(3) = (20.0 * d - (8.0 * v1 + 12.0 * v0) * h - (3.0 * a0 - a1) * h2) / (2.0 * h3);
  c.col(4) = (-30.0 * d + (14.0 * v1 + 16.0 * v0) * h + (3.0 * a0 - 2.0 * a1) * h2) / (2.0 * h4);
  c.col(5) = (12.0 * d - 6.0 * (v1 + v0) * h + (a1 - a0) * h2) / (2.0 * h5);
  return c;
}

/// n×6 coefficients (c4 = c5 = 0) of the cubic through (q0, v0) at 0 and (q1, v1) at h.
Eigen::MatrixXd cubic_coeffs(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                             const Eigen::VectorXd& q1, const Eigen::VectorXd& v1, double h) {
  const Eigen::VectorXd d = q1 - q0;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(q0.size(), 6);
  c.col(0) = q0;
  c.col(1) = v0;
  c.col(2) = (3.0 * d - (2.0 * v0 + v1) * h) / (h * h);
  c.col(3) = (-2.0 * d + (v0 + v1) * h) / (h * h * h);
  return c;
}

/// Heuristic interior derivative at knot k from the adjacent slopes s_a, s_b:
/// their mean if they have the same sign, else 0 [Siciliano 2009, (4.12)].
double heuristic(double s_a, double s_b) {
  if ((s_a > 0.0 && s_b > 0.0) || (s_a < 0.0 && s_b < 0.0)) return 0.5 * (s_a + s_b);
  return 0.0;
}

/// Quintic smoothstep s(x) = 10x³ − 15x⁴ + 6x⁵ and its first two x-derivatives.
void smoothstep5(double x, double& s, double& ds, double& dds) {
  const double x2 = x * x, x3 = x2 * x;
  s = x3 * (10.0 - 15.0 * x + 6.0 * x2);
  ds = 30.0 * x2 * (1.0 - 2.0 * x + x2);
  dds = 60.0 * x * (1.0 - 3.0 * x + 2.0 * x2);
}

}  // namespace

JointTrajectory JointTrajectory::cubic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                       double T, const Eigen::VectorXd& u0,
                                       const Eigen::VectorXd& u1) {
  check_vector("JointTrajectory::cubic q0", q0, q0.size());
  check_vector("JointTrajectory::cubic q1", q1, q0.size());
  check_duration("JointTrajectory::cubic T", T);
  const Eigen::Index n = q0.size();
  JointTrajectory traj;
  traj.dim_ = static_cast<int>(n);
  traj.breaks_ = {0.0, T};
  traj.coeffs_.push_back(cubic_coeffs(q0, or_zero("JointTrajectory::cubic u0", u0, n), q1,
                                      or_zero("JointTrajectory::cubic u1", u1, n), T));
  return traj;
}

JointTrajectory JointTrajectory::quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                         double T) {
  return quintic(q0, q1, T, {}, {}, {}, {});
}

JointTrajectory JointTrajectory::quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                         double T, const Eigen::VectorXd& u0,
                                         const Eigen::VectorXd& u1, const Eigen::VectorXd& du0,
                                         const Eigen::VectorXd& du1) {
  check_vector("JointTrajectory::quintic q0", q0, q0.size());
  check_vector("JointTrajectory::quintic q1", q1, q0.size());
  check_duration("JointTrajectory::quintic T", T);
  const Eigen::Index n = q0.size();
  JointTrajectory traj;
  traj.dim_ = static_cast<int>(n);
  traj.breaks_ = {0.0, T};
  traj.coeffs_.push_back(quintic_coeffs(q0, or_zero("JointTrajectory::quintic u0", u0, n),
                                        or_zero("JointTrajectory::quintic du0", du0, n), q1,
                                        or_zero("JointTrajectory::quintic u1", u1, n),
                                        or_zero("JointTrajectory::quintic du1", du1, n), T));
  return traj;
}

JointTrajectory JointTrajectory::via_points(const std::vector<Eigen::VectorXd>& q,
                                            const std::vector<double>& times,
                                            ViaContinuity continuity) {
  if (q.size() < 2) throw SizeError("JointTrajectory::via_points: expected at least 2 points");
  check_size("JointTrajectory::via_points times", static_cast<Eigen::Index>(times.size()),
             static_cast<Eigen::Index>(q.size()));
  const Eigen::Index n = q[0].size();
  for (const auto& qk : q) check_vector("JointTrajectory::via_points q[k]", qk, n);
  if (times[0] != 0.0)
    throw DomainError("JointTrajectory::via_points: times[0] must be 0, got " +
                      std::to_string(times[0]));
  for (std::size_t k = 1; k < times.size(); ++k)
    if (!std::isfinite(times[k]) || !(times[k] > times[k - 1]))
      throw DomainError(
          "JointTrajectory::via_points: times must be finite and strictly "
          "increasing (index " +
          std::to_string(k) + ")");

  const int K = static_cast<int>(q.size()) - 1;  // segments
  std::vector<double> h(K);
  for (int k = 0; k < K; ++k) h[k] = times[k + 1] - times[k];
  // Velocities v_k and accelerations a_k at the knots (n × (K+1)), zero at both ends.
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(n, K + 1), a = Eigen::MatrixXd::Zero(n, K + 1);
  if (continuity == ViaContinuity::Acceleration) {
    if (K > 1) {
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(K - 1, K - 1);
      Eigen::MatrixXd rhs(K - 1, n);
      for (int k = 1; k < K; ++k) {  // row k−1
        const double hp = h[k - 1], hn = h[k];
        if (k > 1) A(k - 1, k - 2) = hn;
        A(k - 1, k - 1) = 2.0 * (hp + hn);
        if (k < K - 1) A(k - 1, k) = hp;
        rhs.row(k - 1) =
            (3.0 * (hp * hp * (q[k + 1] - q[k]) + hn * hn * (q[k] - q[k - 1])) / (hp * hn))
                .transpose();
      }
      const Eigen::MatrixXd sol = A.partialPivLu().solve(rhs);  // (K−1)×n
      v.middleCols(1, K - 1) = sol.transpose();
    }
  } else {
    for (int k = 1; k < K; ++k)
      for (Eigen::Index i = 0; i < n; ++i)
        v(i, k) = heuristic((q[k][i] - q[k - 1][i]) / h[k - 1], (q[k + 1][i] - q[k][i]) / h[k]);
    if (continuity == ViaContinuity::QuinticAcceleration)
      for (int k = 1; k < K; ++k)
        for (Eigen::Index i = 0; i < n; ++i)
          a(i, k) = heuristic((v(i, k) - v(i, k - 1)) / h[k - 1], (v(i, k + 1) - v(i, k)) / h[k]);
  }

  JointTrajectory traj;
  traj.dim_ = static_cast<int>(n);
  traj.breaks_ = times;
  for (int k = 0; k < K; ++k) {
    const Eigen::VectorXd v0 = v.col(k), v1 = v.col(k + 1);
    if (continuity == ViaContinuity::QuinticAcceleration) {
      const Eigen::VectorXd a0 = a.col(k), a1 = a.col(k + 1);
      traj.coeffs_.push_back(quintic_coeffs(q[k], v0, a0, q[k + 1], v1, a1, h[k]));
    } else {
      traj.coeffs_.push_back(cubic_coeffs(q[k], v0, q[k + 1], v1, h[k]));
    }
  }
  return traj;
}

JointTrajectory JointTrajectory::trapezoidal(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                             const Eigen::VectorXd& u_max,
                                             const Eigen::VectorXd& du_max) {
  const Eigen::Index n = q0.size();
  check_vector("JointTrajectory::trapezoidal q0", q0, n);
  check_vector("JointTrajectory::trapezoidal q1", q1, n);
  check_vector("JointTrajectory::trapezoidal u_max", u_max, n);
  check_vector("JointTrajectory::trapezoidal du_max", du_max, n);
  if ((u_max.array() <= 0.0).any() || (du_max.array() <= 0.0).any())
    throw DomainError("JointTrajectory::trapezoidal: limits u_max, du_max must be > 0");
  const Eigen::VectorXd d = q1 - q0;
  // Limits of the path parameter s ∈ [0, 1]: ṡ ≤ V, s̈ ≤ A.
  double V = std::numeric_limits<double>::infinity(), A = V;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (d[i] == 0.0) continue;
    V = std::min(V, u_max[i] / std::abs(d[i]));
    A = std::min(A, du_max[i] / std::abs(d[i]));
  }
  JointTrajectory traj;
  traj.dim_ = static_cast<int>(n);
  if (!std::isfinite(V)) {  // q1 = q0: a constant, zero-duration trajectory
    traj.breaks_ = {0.0, 0.0};
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, 6);
    c.col(0) = q0;
    traj.coeffs_.push_back(c);
    return traj;
  }
  double ta, T;
  if (V * V <= A) {  // trapezoid: cruise at V
    ta = V / A;
    T = 1.0 / V + ta;
  } else {  // triangle: peak ṡ = A t_a < V
    ta = 1.0 / std::sqrt(A);
    T = 2.0 * ta;
  }
  const double Vp = A * ta;             // peak ṡ
  const double sa = 0.5 * A * ta * ta;  // s at the end of the acceleration phase
  auto segment = [&](double s0, double ds0, double dds0) {
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, 6);
    c.col(0) = q0 + s0 * d;
    c.col(1) = ds0 * d;
    c.col(2) = 0.5 * dds0 * d;
    return c;
  };
  traj.breaks_.push_back(0.0);
  traj.coeffs_.push_back(segment(0.0, 0.0, A));
  traj.breaks_.push_back(ta);
  if (T - 2.0 * ta > 0.0) {
    traj.coeffs_.push_back(segment(sa, Vp, 0.0));
    traj.breaks_.push_back(T - ta);
  }
  traj.coeffs_.push_back(segment(1.0 - sa, Vp, -A));
  traj.breaks_.push_back(T);
  return traj;
}

void JointTrajectory::sample(double t, JointSample& out) const {
  if (coeffs_.empty()) throw StateError("JointTrajectory::sample: empty trajectory");
  if (!std::isfinite(t)) throw DomainError("JointTrajectory::sample: t is not finite");
  check_size("JointTrajectory::sample out.q", out.q.size(), dim_);
  check_size("JointTrajectory::sample out.u", out.u.size(), dim_);
  check_size("JointTrajectory::sample out.du", out.du.size(), dim_);
  const bool jerk = out.ddu.size() != 0;
  if (jerk) check_size("JointTrajectory::sample out.ddu", out.ddu.size(), dim_);
  // Outside [0, T] the reference holds the end point at rest (u = u̇ = 0), whatever the
  // boundary velocities of the polynomial are.
  const bool outside = t < 0.0 || t > breaks_.back();
  t = std::min(std::max(t, 0.0), breaks_.back());
  // k = number of interior breaks ≤ t.
  const auto it = std::upper_bound(breaks_.begin() + 1, breaks_.end() - 1, t);
  const std::size_t k = static_cast<std::size_t>(it - (breaks_.begin() + 1));
  const Eigen::MatrixXd& c = coeffs_[k];
  const double tau = t - breaks_[k];
  // Horner: q = Σ c_j τʲ, u = Σ j c_j τʲ⁻¹, u̇ = Σ j(j−1) c_j τʲ⁻² (coefficient-wise, no temporaries).
  out.q = c.col(5);
  for (int j = 4; j >= 0; --j) out.q = out.q * tau + c.col(j);
  out.u = 5.0 * c.col(5);
  for (int j = 4; j >= 1; --j) out.u = out.u * tau + double(j) * c.col(j);
  out.du = 20.0 * c.col(5);
  for (int j = 4; j >= 2; --j) out.du = out.du * tau + double(j * (j - 1)) * c.col(j);
  if (jerk) {  // u⃛ = Σ j(j−1)(j−2) c_j τʲ⁻³
    out.ddu = 60.0 * c.col(5);
    for (int j = 4; j >= 3; --j) out.ddu = out.ddu * tau + double(j * (j - 1) * (j - 2)) * c.col(j);
  }
  if (outside) {
    out.u.setZero();
    out.du.setZero();
    if (jerk) out.ddu.setZero();
  }
}

JointSample JointTrajectory::operator()(double t) const {
  JointSample s(dim_);
  sample(t, s);
  return s;
}

// ---- task-space paths ----------------------------------------------------------------

LinePath::LinePath(const Transform& T0, const Transform& T1, double T) : T0_(T0), T_(T) {
  check_finite("LinePath T0.r", T0.r);
  check_finite("LinePath T1.r", T1.r);
  check_rotation_matrix("LinePath T0.C", T0.C);
  check_rotation_matrix("LinePath T1.C", T1.C);
  check_duration("LinePath T", T);
  dr_ = T1.r - T0.r;
  phi_ = log_so3(T1.C * T0.C.transpose());
}

PoseSample LinePath::sample(double t) const {
  if (!std::isfinite(t)) throw DomainError("LinePath::sample: t is not finite");
  const double x = std::min(std::max(t / T_, 0.0), 1.0);
  double s, ds, dds;
  smoothstep5(x, s, ds, dds);
  ds /= T_;
  dds /= T_ * T_;
  PoseSample out;
  out.T.r = T0_.r + s * dr_;
  out.T.C = exp_so3(s * phi_) * T0_.C;
  out.twist << ds * dr_, ds * phi_;
  out.acc << dds * dr_, dds * phi_;
  return out;
}

CirclePath::CirclePath(const Vector3& center, const Vector3& normal, const Vector3& e0,
                       double radius, double period, const Matrix3& C, double turns, double ramp)
    : CirclePath(center, normal, e0, radius, period, C, C, turns, ramp) {}

CirclePath::CirclePath(const Vector3& center, const Vector3& normal, const Vector3& e0,
                       double radius, double period, const Matrix3& C0, const Matrix3& C1,
                       double turns, double ramp)
    : c_(center), rho_(radius), turns_(turns), ramp_(ramp), C0_(C0) {
  check_finite("CirclePath center", center);
  check_finite("CirclePath normal", normal);
  check_finite("CirclePath e0", e0);
  check_rotation_matrix("CirclePath C0", C0);
  check_rotation_matrix("CirclePath C1", C1);
  if (!std::isfinite(radius) || !(radius > 0.0))
    throw DomainError("CirclePath: radius must be finite and > 0");
  check_duration("CirclePath period", period);
  if (!std::isfinite(turns) || !(turns > 0.0))
    throw DomainError("CirclePath: turns must be finite and > 0");
  if (!std::isfinite(ramp) || ramp < 0.0 || ramp > turns * period)
    throw DomainError("CirclePath: ramp must be in [0, turns·period]");
  const double nn = normal.norm();
  if (!(nn > 0.0)) throw DomainError("CirclePath: normal must be non-zero");
  const Vector3 n = normal / nn;
  const Vector3 e = e0 - n * n.dot(e0);
  if (!(e.norm() > 1e-9 * std::max(1.0, e0.norm())))
    throw DomainError("CirclePath: e0 must not be parallel to the normal");
  e0_ = e.normalized();
  e1_ = n.cross(e0_);
  omega_ = 2.0 * kPi / period;
  duration_ = turns * period + ramp;
  phi_ = log_so3(C1 * C0.transpose());
}

void CirclePath::angle(double t, double& theta, double& dtheta, double& ddtheta) const {
  t = std::min(std::max(t, 0.0), duration_);
  const double total = 2.0 * kPi * turns_;
  if (ramp_ <= 0.0) {
    theta = omega_ * t;
    dtheta = omega_;
    ddtheta = 0.0;
    return;
  }
  // Ramp-up on [0, r]: θ̇ = Ω σ(x), x = t/r, θ = Ω r (5/2 x⁴ − 3x⁵ + x⁶), θ̈ = Ω σ'(x)/r.
  auto ramp_up = [this](double tr, double& th, double& dth, double& ddth) {
    const double x = tr / ramp_;
    double s, ds, dds;
    smoothstep5(x, s, ds, dds);
    const double x4 = x * x * x * x;
    th = omega_ * ramp_ * x4 * (2.5 - 3.0 * x + x * x);
    dth = omega_ * s;
    ddth = omega_ * ds / ramp_;
  };
  if (t <= ramp_) {
    ramp_up(t, theta, dtheta, ddtheta);
  } else if (t < duration_ - ramp_) {
    theta = 0.5 * omega_ * ramp_ + omega_ * (t - ramp_);
    dtheta = omega_;
    ddtheta = 0.0;
  } else {  // mirror image of the ramp-up
    ramp_up(duration_ - t, theta, dtheta, ddtheta);
    theta = total - theta;
    ddtheta = -ddtheta;
  }
}

PoseSample CirclePath::sample(double t) const {
  if (!std::isfinite(t)) throw DomainError("CirclePath::sample: t is not finite");
  double th, dth, ddth;
  angle(t, th, dth, ddth);
  const double ct = std::cos(th), st = std::sin(th);
  const Vector3 radial = ct * e0_ + st * e1_;
  const Vector3 tangent = -st * e0_ + ct * e1_;
  const double total = 2.0 * kPi * turns_;
  PoseSample out;
  out.T.r = c_ + rho_ * radial;
  out.T.C = exp_so3((th / total) * phi_) * C0_;
  out.twist << rho_ * dth * tangent, (dth / total) * phi_;
  out.acc << rho_ * ddth * tangent - rho_ * dth * dth * radial, (ddth / total) * phi_;
  return out;
}

}  // namespace rodyn
