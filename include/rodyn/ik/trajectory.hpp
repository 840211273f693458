#pragma once
/// Reference trajectories: joint-space piecewise polynomials (cubic, quintic, via points,
/// synchronized trapezoidal velocity profile) and task-space paths of a frame (straight line
/// with slerp orientation, circle), each returning position, velocity and acceleration at t.
///
/// Joint trajectories work on a vector of joint coordinates of size `dimension()`: use them
/// for models without a free-flyer (q ∈ ℝⁿ with nq = nv = n; q* = q, u* = q̇*, u̇* = q̈*), or
/// on velocity-coordinate vectors (e.g. the joint part of q). They do not know about quaternions.
/// Task-space samples are in world axes: twist = [v; ω] with v = d/dt I_r_IF (velocity of the
/// frame origin) and ω = I_ω_IF; acc = d/dt twist = [r̈; ω̇] (classical, not spatial, acceleration).
/// Ref: [RD: 2.8 Trajectory control], [Siciliano 2009, 4.2 (joint-space trajectories, via
/// points, trapezoidal profile), 4.3–4.4 (operational-space paths, orientation)],
/// [Biagiotti & Melchiorri 2008, 3.2, 3.4].

#include <vector>

#include <Eigen/Core>

#include "rodyn/math/transform.hpp"
#include "rodyn/math/types.hpp"

namespace rodyn {

/// Joint-space reference at time t: q*(t) (dimension), u*(t) = q̇*(t), u̇*(t) = q̈*(t).
struct JointSample {
  Eigen::VectorXd q, u, du;
  /// Jerk d³q/dt³ (the flat-output feed-forward of multirotors needs it). Filled by
  /// JointTrajectory::sample when sized n; an empty vector is left alone (not computed).
  Eigen::VectorXd ddu;
  JointSample() = default;
  /// All four vectors sized n (zero).
  explicit JointSample(int n)
      : q(Eigen::VectorXd::Zero(n)),
        u(Eigen::VectorXd::Zero(n)),
        du(Eigen::VectorXd::Zero(n)),
        ddu(Eigen::VectorXd::Zero(n)) {}
};

/// How via_points joins its segments (way points q_k at times t_k, k = 0…K).
///   Velocity:      cubic segments; interior velocities by the heuristic of [Siciliano 2009, (4.12)]
///                  q̇_k = ½(v_k + v_{k+1}) if sign v_k = sign v_{k+1}, else 0
///                  (v_k = (q_k − q_{k−1})/(t_k − t_{k−1})); zero end velocities; C¹.
///   Acceleration:  clamped cubic spline (zero end velocities, interior velocities from the
///                  tridiagonal continuity-of-acceleration system [Siciliano 2009, (4.16)]); C².
///   QuinticAcceleration: quintic segments, interior velocities by the Velocity heuristic and
///                  accelerations by the same heuristic on the velocities; zero end velocities
///                  and accelerations; C².
enum class ViaContinuity { Velocity, Acceleration, QuinticAcceleration };

/// Piecewise-polynomial joint trajectory through way points (cubic or quintic segments), or a
/// trapezoidal (velocity/acceleration-limited) point-to-point profile. Each segment k covers
/// [t_k, t_{k+1}] with q(t) = Σⱼ c_kj τʲ, τ = t − t_k (degree ≤ 5).
/// Evaluation allocates nothing.
class JointTrajectory {
 public:
  JointTrajectory() = default;

  /// Cubic q(τ) = a₀ + a₁τ + a₂τ² + a₃τ³ with q(0) = q0, q̇(0) = u0, q(T) = q1, q̇(T) = u1:
  ///   a₂ = (3Δ − (2u0 + u1)T)/T²,  a₃ = (−2Δ + (u0 + u1)T)/T³,  Δ = q1 − q0
  /// Ref: [Siciliano 2009, (4.1)-(4.2)].
  /// @param u0,u1 boundary velocities (n), empty = zero   @param T > 0 duration (s)
  /// @throws SizeError on mismatched sizes, DomainError on non-finite input or T ≤ 0
  static JointTrajectory cubic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double T,
                               const Eigen::VectorXd& u0 = {}, const Eigen::VectorXd& u1 = {});

  /// Quintic with zero boundary velocities and accelerations:
  ///   q(t) = q0 + Δ (10 s³ − 15 s⁴ + 6 s⁵),  s = t/T
  /// Ref: [Siciliano 2009, 4.2.1], [Biagiotti & Melchiorri 2008, 2.1.5].
  /// @throws SizeError, DomainError (T ≤ 0, non-finite)
  static JointTrajectory quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double T);

  /// Quintic with boundary positions, velocities and accelerations (6 conditions per joint).
  /// @param u0,u1,du0,du1 (n) each, empty = zero
  /// @throws SizeError, DomainError (T ≤ 0, non-finite)
  static JointTrajectory quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double T,
                                 const Eigen::VectorXd& u0, const Eigen::VectorXd& u1,
                                 const Eigen::VectorXd& du0, const Eigen::VectorXd& du1);

  /// Through way points q[k] at times[k] (times[0] = 0, strictly increasing, K+1 ≥ 2 points),
  /// joined as selected by `continuity` (see ViaContinuity); zero velocity at both ends.
  /// @throws SizeError (counts, sizes), DomainError (times not increasing from 0, non-finite)
  static JointTrajectory via_points(const std::vector<Eigen::VectorXd>& q,
                                    const std::vector<double>& times,
                                    ViaContinuity continuity = ViaContinuity::Velocity);

  /// Synchronized trapezoidal (bang-coast-bang) profile on the straight joint-space line
  /// q(t) = q0 + s(t) Δ: the scalar s has ṡ_max = minᵢ u_max,i/|Δᵢ|, s̈_max = minᵢ du_max,i/|Δᵢ|
  /// and the minimum-time trapezoid (or triangle, if ṡ_max is not reached) for those limits:
  ///   t_a = ṡ_max/s̈_max, T = 1/ṡ_max + t_a      if ṡ_max² ≤ s̈_max
  ///   t_a = 1/√s̈_max,    T = 2 t_a              otherwise
  /// so that every joint starts and stops together, |q̇ᵢ| ≤ u_max,i and |q̈ᵢ| ≤ du_max,i, and
  /// one joint saturates its limit. q1 = q0 gives a zero-duration trajectory.
  /// Ref: [Siciliano 2009, 4.2.2], [Biagiotti & Melchiorri 2008, 3.2, 5.1 (synchronization)].
  /// @param u_max,du_max (n) positive limits
  /// @throws SizeError, DomainError (non-finite, non-positive limits)
  static JointTrajectory trapezoidal(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                     const Eigen::VectorXd& u_max, const Eigen::VectorXd& du_max);

  /// Total duration (s) (0 for an empty trajectory).
  double duration() const { return breaks_.empty() ? 0.0 : breaks_.back(); }

  /// Number of joint coordinates n.
  int dimension() const { return dim_; }

  /// Number of polynomial segments.
  int segments() const { return static_cast<int>(coeffs_.size()); }

  /// Segment boundaries t_0 = 0 < t_1 < … (segments() + 1 values).
  const std::vector<double>& breaks() const { return breaks_; }

  /// q*(t), u*(t), u̇*(t). Outside [0, duration()] the reference holds the nearest end point at
  /// rest: q* = q(0) or q(T), u* = u̇* = 0 (whatever the boundary velocities).
  /// No heap allocation.
  /// @param out pre-sized by the caller: out.q, out.u, out.du of size dimension()
  /// @throws SizeError if out is not sized, StateError for an empty trajectory,
  ///         DomainError for non-finite t
  void sample(double t, JointSample& out) const;

  /// Convenience: a freshly allocated sample (allocates).
  JointSample operator()(double t) const;

 private:
  int dim_ = 0;
  std::vector<double> breaks_;           ///< segments()+1 times
  std::vector<Eigen::MatrixXd> coeffs_;  ///< per segment n×6, column j = coefficient of τʲ
};

/// Task-space reference of a frame at time t: pose T_IF*, twist [v; ω] and acceleration
/// [r̈; ω̇], world axes.
struct PoseSample {
  Transform T;
  Vector6 twist = Vector6::Zero();
  Vector6 acc = Vector6::Zero();
};

/// A task-space path of one frame, parametrized by time on [0, duration()].
class TaskTrajectory {
 public:
  virtual ~TaskTrajectory() = default;
  virtual double duration() const = 0;
  /// Pose, twist, acceleration at t clamped to [0, duration()]. No heap allocation.
  virtual PoseSample sample(double t) const = 0;
};

/// Straight line from T0 to T1: position by a quintic time law s(t) (zero end velocities and
/// accelerations), orientation by slerp along the same law:
///   r(t) = r0 + s(t)(r1 − r0),   C(t) = exp(s(t) φ) C0,  φ = log(C1 C0ᵀ) (world axes)
///   v = ṡ (r1 − r0), ω = ṡ φ,  r̈ = s̈ (r1 − r0),  ω̇ = s̈ φ
/// Ref: [Siciliano 2009, 4.3.3 (segment), 4.4.3 (angle-axis orientation)].
class LinePath : public TaskTrajectory {
 public:
  /// @param T > 0 duration   @throws DomainError (non-finite, T ≤ 0, C not a rotation)
  LinePath(const Transform& T0, const Transform& T1, double T);
  double duration() const override { return T_; }
  PoseSample sample(double t) const override;

 private:
  Transform T0_;
  Vector3 dr_;
  Vector3 phi_;
  double T_;
};

/// Circle of radius ρ about `center` in the plane with unit normal n, starting at angle 0 on
/// the axis e0 (projected into the plane and normalized), e1 = n × e0, period P, for `turns`
/// turns:
///   r(t) = c + ρ (cos θ e0 + sin θ e1),   v = ρ θ̇ (−sin θ e0 + cos θ e1),
///   r̈ = ρ θ̈ (−sin θ e0 + cos θ e1) − ρ θ̇² (cos θ e0 + sin θ e1)
/// Angle law: θ̇ = Ω = 2π/P, or, with ramp > 0 (smooth start and stop), θ̇ = Ω σ(t/ramp) on
/// [0, ramp] and symmetric at the end, σ(x) = 10x³ − 15x⁴ + 6x⁵ (quintic rate ramp: θ, θ̇, θ̈
/// continuous, θ̇ = θ̈ = 0 at both ends); total angle 2π·turns, duration turns·P + ramp.
/// Orientation: constant C, or slerp C(t) = exp(s φ) C0, φ = log(C1 C0ᵀ), s = θ/(2π·turns).
/// Ref: [Siciliano 2009, 4.3.3 (circle)].
class CirclePath : public TaskTrajectory {
 public:
  /// @throws DomainError (non-finite, ρ ≤ 0, P ≤ 0, turns ≤ 0, ramp < 0 or ramp > turns·P,
  ///         |n| = 0, e0 parallel to n, C not a rotation)
  CirclePath(const Vector3& center, const Vector3& normal, const Vector3& e0, double radius,
             double period, const Matrix3& C, double turns = 1.0, double ramp = 0.0);
  /// Orientation slerped from C0 to C1 along the angle.
  CirclePath(const Vector3& center, const Vector3& normal, const Vector3& e0, double radius,
             double period, const Matrix3& C0, const Matrix3& C1, double turns = 1.0,
             double ramp = 0.0);
  double duration() const override { return duration_; }
  PoseSample sample(double t) const override;

  /// θ(t), θ̇(t), θ̈(t) of the angle law (t clamped).
  void angle(double t, double& theta, double& dtheta, double& ddtheta) const;

 private:
  Vector3 c_, e0_, e1_;
  double rho_, omega_, turns_, ramp_, duration_;
  Matrix3 C0_;
  Vector3 phi_;
};

}  // namespace rodyn
