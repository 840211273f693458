#pragma once
/// Flat-output references for multirotor flight: hover at a point, a sequence of waypoints
/// joined by rest-to-rest quintics, and a figure-eight (Lissajous 1:2), each giving
/// position, velocity, acceleration, jerk and yaw at any time (world axes, z up).
/// Ref: [Mellinger, Kumar 2011] (differential flatness), [Siciliano 2009, (4.5)] (quintic).

#include <vector>

#include "rodyn/aerial/multirotor/control.hpp"

namespace rodyn {

/// One waypoint: reach (r, ψ) at time t, at rest.
struct Waypoint {
  double t = 0.0;               ///< arrival time (s), strictly increasing along the list
  Vector3 r = Vector3::Zero();  ///< position (m), world
  double yaw = 0.0;             ///< ψ (rad)
};

/// A time-parametrized flat output r(t), ψ(t) with its derivatives up to the jerk.
class FlightReference {
 public:
  enum class Kind { Hover, Waypoints, FigureEight };

  /// Hold r, ψ for all t:  r(t) = r,  ṙ = r̈ = r⃛ = 0.
  /// @throws DomainError if r or ψ is not finite.
  static FlightReference hover(const Vector3& r, double yaw = 0.0);

  /// Start at (r₀, ψ₀) at t = 0, then rest-to-rest quintics between consecutive waypoints
  /// (hold the first until its time when it is > 0, hold the last after its time):
  ///   p(t) = p_k + (p_{k+1} − p_k) s((t − t_k)/(t_{k+1} − t_k)),  s(τ) = 10τ³ − 15τ⁴ + 6τ⁵
  /// @throws DomainError if a value is not finite, times are not increasing from > 0.
  static FlightReference waypoints(const Vector3& r0, double yaw0, std::vector<Waypoint> wps);

  /// Figure-eight in the horizontal plane through `center`, x amplitude A, y amplitude A/2,
  /// period T, yaw held at ψ:
  ///   r(t) = c + (A sin Ωt, ½A sin 2Ωt, 0),  Ω = 2π/T   (ṙ(0) = (AΩ, AΩ, 0): start on it moving)
  /// @throws DomainError if A < 0, T ≤ 0 or values are not finite.
  static FlightReference figure_eight(const Vector3& center, double amplitude, double period,
                                      double yaw = 0.0);

  /// The flat output at time t (t < 0 is treated as 0). No heap allocation.
  FlatOutput at(double t) const;

  Kind kind() const { return kind_; }
  /// End of the motion (last waypoint time; 0 for hover; the period for the figure-eight).
  double end_time() const;

 private:
  Kind kind_ = Kind::Hover;
  Vector3 r0_ = Vector3::Zero();
  double yaw0_ = 0.0;
  std::vector<Waypoint> wps_;
  double amplitude_ = 0.0, period_ = 1.0;
};

}  // namespace rodyn
