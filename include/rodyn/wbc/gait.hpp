#pragma once
/// A periodic gait for the whole-body controller (trot, pace, walk, bound …): the schedule of
/// each foot's swings, the commanded velocity with its ramps, and a Raibert-style foothold.
///   swing j of foot k   [t_kj, t_kj + T_sw),  t_kj = t₀ + (j + φ_k) T,  T_sw = (1 − β) T,
///                       started only while t_kj < t₁                 (β: duty factor)
///   command             v(t) = r(t) v*,  r = σ((t − t₀)/T_r) up, 1, σ((t₁ − t)/T_r) down
///   foothold            p_td = c + D(t_td) − D(t) + p_nom + ½ T_st v(t_td) + k (v_C − v(t))
/// with D(t) = ∫ v dt the commanded displacement, c and v_C the measured CoM and its velocity,
/// p_nom the foot's offset from the CoM at rest, T_st = β T, and k the Raibert gain
/// (√(z_C / g) by default, the capture-point time constant).
/// Ref: [Raibert 1986, ch. 2], [RD: legged robots, gaits].

#include <vector>

#include "rodyn/math/types.hpp"

namespace rodyn {

/// Settings of PeriodicGait; the gait is off while end ≤ start (the default).
struct GaitSettings {
  double start = 0.0, end = 0.0;  ///< t₀, t₁ (s): swings begin in [t₀, t₁) only
  double period = 0.5;            ///< T (s)
  double duty = 0.6;              ///< β ∈ (0, 1): the stance share of a period
  std::vector<double> phase;      ///< φ_k ∈ [0, 1), one per foot (the controller's feet order)
  double height = 0.08;           ///< swing apex above the lift-off height (m)
  Vector3 velocity = Vector3::Zero();  ///< v*, world x and y (z must be 0), m/s
  double ramp = 1.0;                   ///< T_r (s), the ramps up after t₀ and down before t₁
  double raibert_gain = -1.0;          ///< k (s); < 0: √(z_C / g)
  double max_correction = 0.1;         ///< bound of ‖k (v_C − v)‖ (m)
  /// A foot past the middle of its swing that is within this height of its ground height
  /// (the lift-off height of the first swing) has landed: it stands for the rest of the swing.
  double touchdown_height = 0.002;
  double swing_weight = 10.0;  ///< row weight of the swing-foot tasks against the CoM and base
};

class PeriodicGait {
 public:
  PeriodicGait() = default;  ///< off
  /// @throws DomainError (period, duty, phases, ramps that do not fit into [t₀, t₁], …),
  ///         SizeError (phase not one per foot)
  PeriodicGait(const GaitSettings& settings, int feet);

  bool on() const { return on_; }
  const GaitSettings& settings() const { return s_; }
  double swing_duration() const { return (1.0 - s_.duty) * s_.period; }
  double stance_duration() const { return s_.duty * s_.period; }
  /// Whether foot k swings at t; if so, lift_off receives the swing's start time.
  bool swinging(int foot, double t, double& lift_off) const;
  /// The end of the last swing (t₀ when off): the gait is over after it.
  double finish() const { return finish_; }
  /// v(t), v̇(t) and D(t) (zero before t₀, D(t₁) after t₁).
  void command(double t, Vector3& displacement, Vector3& velocity, Vector3& acceleration) const;
  /// The foothold of a swing that touches down at t_td (formula above), on the plane
  /// z = z_ground; g (m/s², > 0) sets the default Raibert gain √((z_C − z_ground) / g).
  Vector3 foothold(double t, double t_td, const Vector3& com, const Vector3& v_com,
                   const Vector3& nominal, double z_ground, double g) const;

 private:
  GaitSettings s_;
  bool on_ = false;
  double finish_ = 0.0;
};

}  // namespace rodyn
