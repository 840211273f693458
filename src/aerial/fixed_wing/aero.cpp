// Fixed-wing aerodynamics: air data, stability/wind axes, lift/drag, body forces and moments.
//
//   q̄ = ½ ρ V_a²                                                        (dynamic pressure)
//   B_v_r = B_v − C_NBᵀ N_w_s − B_w_g,  V_a = ‖B_v_r‖                    (1) [Beard 4.20]
//   α = atan2(w_r, u_r),  β = asin(v_r / V_a)                            (2)
//   C_L(α) = (1 − σ) (C_L_0 + C_L_α α) + σ 2 sign(α) sin²α cos α          (3) [Beard 4.9]
//   σ(α) = 1 − s₁ s₂, s₁ = 1/(1 + e^{M(α−α0)}), s₂ = 1/(1 + e^{−M(α+α0)})  (4) [Beard 4.10]
//   C_D(α) = C_D_p + (C_L_0 + C_L_α α)² / (π e AR)                       (5) [Beard 4.11]
//   f = m C_NBᵀ (0, 0, g) + q̄ S (C_X, C_Y, C_Z) + (T_p, 0, 0)             (6) [Beard 4.18]
//   (ℓ, m, n) = q̄ S (b C_ℓ, c C_m, b C_n) + (−Q_p, 0, 0)                 (7) [Beard 4.19]
// (4) is the book's σ = (1 + e^{−M(α−α0)} + e^{M(α+α0)}) / ((1 + e^{−M(α−α0)})(1 + e^{M(α+α0)}))
// rewritten as a product of logistic functions, which cannot overflow.
#include "rodyn/aerial/fixed_wing/aero.hpp"

#include <cmath>
#include <string>
#include <unsupported/Eigen/AutoDiff>

#include "aerial/fixed_wing/internal/aero.hpp"
#include "aerial/fixed_wing/internal/propulsion.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {

using AdScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;

inline double value_of(double x) { return x; }
inline double value_of(const AdScalar& x) { return x.value(); }

// atan2 for both scalars. Eigen's AutoDiff atan2 builds a dynamic-size temporary (a heap
// allocation); this one keeps the fixed-size derivative:
//   d atan2(y, x) = (x dy − y dx) / (x² + y²)
inline double atan2_t(double y, double x) { return std::atan2(y, x); }
inline AdScalar atan2_t(const AdScalar& y, const AdScalar& x) {
  const double xv = x.value(), yv = y.value(), r2 = xv * xv + yv * yv;
  return AdScalar(std::atan2(yv, xv), (xv * y.derivatives() - yv * x.derivatives()) / r2);
}

// Logistic 1/(1 + e^{−z}) with the exponent clamped to ±700 (e^700 is finite).
template <class S>
S logistic(const S& z) {
  using std::exp;
  const S zc = z > 700.0 ? S(700.0) : (z < -700.0 ? S(-700.0) : z);
  return S(1.0) / (S(1.0) + exp(-zc));
}

template <class S>
S stall_sigma(const FixedWing& ac, const S& alpha) {
  // (4)
  const S s1 = logistic(S(-ac.M * (alpha - ac.alpha0)));
  const S s2 = logistic(S(ac.M * (alpha + ac.alpha0)));
  return S(1.0) - s1 * s2;
}

}  // namespace

namespace internal {

template <class S>
S lift_coefficient_t(const FixedWing& ac, const S& alpha) {
  using std::cos;
  using std::sin;
  // (3)
  const S sigma = stall_sigma(ac, alpha);
  const S linear = ac.C_L_0 + ac.C_L_alpha * alpha;
  const double sgn = alpha >= 0.0 ? 1.0 : -1.0;
  const S sa = sin(alpha);
  const S plate = 2.0 * sgn * sa * sa * cos(alpha);
  return (S(1.0) - sigma) * linear + sigma * plate;
}

template <class S>
S drag_coefficient_t(const FixedWing& ac, const S& alpha) {
  // (5)
  const S cl = ac.C_L_0 + ac.C_L_alpha * alpha;
  return ac.C_D_p + cl * cl / (kPi * ac.e * ac.AR);
}

template <class S>
void body_wrench_t(const FixedWing& ac, const Eigen::Matrix<S, 3, 1>& B_v,
                   const Eigen::Matrix<S, 3, 1>& B_omega, const Eigen::Matrix<S, 3, 3>& C_NB,
                   const Eigen::Matrix<S, 4, 1>& delta, const FixedWingWind& wind,
                   Eigen::Matrix<S, 3, 1>& F, Eigen::Matrix<S, 3, 1>& M,
                   Eigen::Matrix<S, 6, 1>& air) {
  using std::asin;
  using std::cos;
  using std::sin;
  using std::sqrt;
  // (1)-(2): air data
  const Eigen::Matrix<S, 3, 1> B_w = C_NB.transpose() * wind.N_w_s.cast<S>() + wind.B_w_g.cast<S>();
  const Eigen::Matrix<S, 3, 1> v_r = B_v - B_w;
  const S V_a = sqrt(v_r.squaredNorm());
  if (V_a <= 1e-6)
    throw DomainError("fixed_wing_forces: airspeed V_a = " + std::to_string(value_of(V_a)) +
                      " m/s (≤ 1e-6): angle of attack and sideslip undefined");
  const S alpha = atan2_t(v_r[2], v_r[0]);
  const S beta = asin(v_r[1] / V_a);
  const S p = B_omega[0], q = B_omega[1], r = B_omega[2];
  const S de = delta[0], da = delta[1], dr = delta[2];

  // aerodynamic coefficients in body axes
  const S ca = cos(alpha), sa = sin(alpha);
  const S CL = lift_coefficient_t(ac, alpha);
  const S CD = drag_coefficient_t(ac, alpha);
  const S C_X = -CD * ca + CL * sa;
  const S C_X_q = -ac.C_D_q * ca + ac.C_L_q * sa;
  const S C_X_de = -ac.C_D_delta_e * ca + ac.C_L_delta_e * sa;
  const S C_Z = -CD * sa - CL * ca;
  const S C_Z_q = -ac.C_D_q * sa - ac.C_L_q * ca;
  const S C_Z_de = -ac.C_D_delta_e * sa - ac.C_L_delta_e * ca;
  const S cq = ac.c * q / (2.0 * V_a);  // c q / (2 V_a)
  const S bp = ac.b * p / (2.0 * V_a), br = ac.b * r / (2.0 * V_a);
  const S qS = 0.5 * ac.rho * V_a * V_a * ac.S;  // q̄ S

  // propeller
  S T_p, Q_p, Omega;
  propulsion_t(ac, V_a, delta[3], T_p, Q_p, Omega);

  // (6): gravity + aerodynamics + thrust
  const Eigen::Matrix<S, 3, 1> f_g =
      C_NB.transpose() * Eigen::Matrix<S, 3, 1>(S(0.0), S(0.0), S(ac.mass * ac.gravity));
  F[0] = f_g[0] + qS * (C_X + C_X_q * cq + C_X_de * de) + T_p;
  F[1] = f_g[1] + qS * (ac.C_Y_0 + ac.C_Y_beta * beta + ac.C_Y_p * bp + ac.C_Y_r * br +
                        ac.C_Y_delta_a * da + ac.C_Y_delta_r * dr);
  F[2] = f_g[2] + qS * (C_Z + C_Z_q * cq + C_Z_de * de);
  // (7): aerodynamic moments + propeller reaction torque −Q_p about B_x
  M[0] = qS * ac.b *
             (ac.C_ell_0 + ac.C_ell_beta * beta + ac.C_ell_p * bp + ac.C_ell_r * br +
              ac.C_ell_delta_a * da + ac.C_ell_delta_r * dr) -
         Q_p;
  M[1] = qS * ac.c * (ac.C_m_0 + ac.C_m_alpha * alpha + ac.C_m_q * cq + ac.C_m_delta_e * de);
  M[2] = qS * ac.b *
         (ac.C_n_0 + ac.C_n_beta * beta + ac.C_n_p * bp + ac.C_n_r * br + ac.C_n_delta_a * da +
          ac.C_n_delta_r * dr);
  air << V_a, alpha, beta, T_p, Q_p, Omega;
}

template double lift_coefficient_t<double>(const FixedWing&, const double&);
template AdScalar lift_coefficient_t<AdScalar>(const FixedWing&, const AdScalar&);
template double drag_coefficient_t<double>(const FixedWing&, const double&);
template AdScalar drag_coefficient_t<AdScalar>(const FixedWing&, const AdScalar&);
template void body_wrench_t<double>(const FixedWing&, const Eigen::Matrix<double, 3, 1>&,
                                    const Eigen::Matrix<double, 3, 1>&,
                                    const Eigen::Matrix<double, 3, 3>&,
                                    const Eigen::Matrix<double, 4, 1>&, const FixedWingWind&,
                                    Eigen::Matrix<double, 3, 1>&, Eigen::Matrix<double, 3, 1>&,
                                    Eigen::Matrix<double, 6, 1>&);
template void body_wrench_t<AdScalar>(const FixedWing&, const Eigen::Matrix<AdScalar, 3, 1>&,
                                      const Eigen::Matrix<AdScalar, 3, 1>&,
                                      const Eigen::Matrix<AdScalar, 3, 3>&,
                                      const Eigen::Matrix<AdScalar, 4, 1>&, const FixedWingWind&,
                                      Eigen::Matrix<AdScalar, 3, 1>&,
                                      Eigen::Matrix<AdScalar, 3, 1>&,
                                      Eigen::Matrix<AdScalar, 6, 1>&);

}  // namespace internal

Matrix3 C_BS(double alpha) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Matrix3 C;
  C << ca, 0.0, -sa, 0.0, 1.0, 0.0, sa, 0.0, ca;
  return C;
}

Matrix3 C_BW(double alpha, double beta) {
  const double cb = std::cos(beta), sb = std::sin(beta);
  Matrix3 C_SW;
  C_SW << cb, -sb, 0.0, sb, cb, 0.0, 0.0, 0.0, 1.0;
  return C_BS(alpha) * C_SW;
}

AirData air_data(const Vector3& B_v, const Matrix3& C_NB, const FixedWingWind& wind) {
  AirData d;
  d.B_v_r = B_v - C_NB.transpose() * wind.N_w_s - wind.B_w_g;
  d.V_a = d.B_v_r.norm();
  if (!std::isfinite(d.V_a)) throw DomainError("air_data: non-finite velocity or wind");
  if (d.V_a <= 1e-6)
    throw DomainError("air_data: airspeed V_a = " + std::to_string(d.V_a) +
                      " m/s (≤ 1e-6): angle of attack and sideslip undefined");
  d.alpha = std::atan2(d.B_v_r.z(), d.B_v_r.x());
  d.beta = std::asin(d.B_v_r.y() / d.V_a);
  return d;
}

double stall_blending(const FixedWing& aircraft, double alpha) {
  return stall_sigma(aircraft, alpha);
}

double lift_coefficient(const FixedWing& aircraft, double alpha) {
  return internal::lift_coefficient_t(aircraft, alpha);
}

double drag_coefficient(const FixedWing& aircraft, double alpha) {
  return internal::drag_coefficient_t(aircraft, alpha);
}

FixedWingForces fixed_wing_forces(const FixedWing& aircraft, const Vector3& B_v,
                                  const Vector3& B_omega, const Matrix3& C_NB,
                                  const FixedWingControls& controls, const FixedWingWind& wind) {
  FixedWingForces out;
  Eigen::Matrix<double, 6, 1> air;
  const Vector4 delta = controls.vector();
  if (!B_v.allFinite() || !B_omega.allFinite() || !C_NB.allFinite() || !delta.allFinite())
    throw DomainError("fixed_wing_forces: non-finite velocity, rates, attitude or controls");
  internal::body_wrench_t<double>(aircraft, B_v, B_omega, C_NB, delta, wind, out.F, out.M, air);
  out.V_a = air[0];
  out.alpha = air[1];
  out.beta = air[2];
  out.T_p = air[3];
  out.Q_p = air[4];
  out.Omega = air[5];
  return out;
}

}  // namespace rodyn
