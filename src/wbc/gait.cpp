// The periodic gait (include/rodyn/wbc/gait.hpp).
//   ramp        σ(s) = 10 s³ − 15 s⁴ + 6 s⁵,  I(s) = ∫₀ˢ σ = 5/2 s⁴ − 3 s⁵ + s⁶  (I(1) = ½)  (1)
//   D(t)        v* (T_r I(s_up) + (t − t₀ − T_r) + T_r (½ − I(s_down)))  piecewise       (2)
#include "rodyn/wbc/gait.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {

namespace {

// (1): σ, σ', ∫σ on s ∈ [0, 1] (clamped)
void ramp(double s, double& r, double& dr, double& integral) {
  s = std::clamp(s, 0.0, 1.0);
  r = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  dr = 30.0 * s * s * (1.0 - s) * (1.0 - s);
  integral = s * s * s * s * (2.5 - 3.0 * s + s * s);
}

}  // namespace

PeriodicGait::PeriodicGait(const GaitSettings& settings, int feet) : s_(settings) {
  if (!(s_.end > s_.start)) return;  // off
  const std::string where = "gait: ";
  if (!std::isfinite(s_.start) || !std::isfinite(s_.end) || s_.start < 0.0)
    throw DomainError(where + "start and end must be finite times >= 0");
  if (!(s_.period > 0.0) || !std::isfinite(s_.period))
    throw DomainError(where + "period must be a finite value > 0");
  if (!(s_.duty > 0.0 && s_.duty < 1.0))
    throw DomainError(where + "duty must be in (0, 1), got " + std::to_string(s_.duty));
  check_size("gait: phase (one per foot)", static_cast<Eigen::Index>(s_.phase.size()), feet);
  for (const double p : s_.phase)
    if (!(p >= 0.0 && p < 1.0)) throw DomainError(where + "every phase must be in [0, 1)");
  if (!std::isfinite(s_.height) || s_.height < 0.0)
    throw DomainError(where + "height must be a finite value >= 0");
  if (!s_.velocity.allFinite() || s_.velocity.z() != 0.0)
    throw DomainError(where + "velocity must be finite and horizontal (z = 0)");
  if (!(s_.ramp >= 0.0) || 2.0 * s_.ramp > s_.end - s_.start)
    throw DomainError(where + "the ramps (2 × ramp) must fit into [start, end]");
  if (!std::isfinite(s_.raibert_gain)) throw DomainError(where + "raibert_gain must be finite");
  check_nonnegative("gait: max_correction", s_.max_correction);
  check_nonnegative("gait: touchdown_height", s_.touchdown_height);
  check_nonnegative("gait: swing_weight", s_.swing_weight);
  on_ = true;
  finish_ = s_.start;
  for (int k = 0; k < feet; ++k) {
    // the last j with t_kj < t₁
    const double j = std::ceil((s_.end - s_.start) / s_.period - s_.phase[k]) - 1.0;
    if (j >= 0.0)
      finish_ = std::max(finish_, s_.start + (j + s_.phase[k]) * s_.period + swing_duration());
  }
}

bool PeriodicGait::swinging(int foot, double t, double& lift_off) const {
  if (!on_ || t < s_.start) return false;
  const double j = std::floor((t - s_.start) / s_.period - s_.phase[foot]);
  if (j < 0.0) return false;
  const double t0 = s_.start + (j + s_.phase[foot]) * s_.period;
  if (t0 >= s_.end || t >= t0 + swing_duration()) return false;
  lift_off = t0;
  return true;
}

// (2)
void PeriodicGait::command(double t, Vector3& displacement, Vector3& velocity,
                           Vector3& acceleration) const {
  displacement = velocity = acceleration = Vector3::Zero();
  if (!on_ || t <= s_.start) return;
  const double Tr = s_.ramp, t0 = s_.start, t1 = s_.end;
  double r = 1.0, dr = 0.0, D = 0.0, I;
  if (Tr > 0.0 && t < t0 + Tr) {
    ramp((t - t0) / Tr, r, dr, I);
    D = Tr * I;
    dr /= Tr;
  } else if (t < t1 - Tr) {
    D = 0.5 * Tr + (t - t0 - Tr);
  } else {
    const double s = Tr > 0.0 ? (t1 - t) / Tr : 0.0;
    ramp(s, r, dr, I);
    dr = Tr > 0.0 ? -dr / Tr : 0.0;
    D = 0.5 * Tr + (t1 - t0 - 2.0 * Tr) + Tr * (0.5 - I);
  }
  displacement = D * s_.velocity;
  velocity = r * s_.velocity;
  acceleration = dr * s_.velocity;
}

Vector3 PeriodicGait::foothold(double t, double t_td, const Vector3& com, const Vector3& v_com,
                               const Vector3& nominal, double z_ground, double g) const {
  Vector3 D_now, v_now, a, D_td, v_td;
  command(t, D_now, v_now, a);
  command(t_td, D_td, v_td, a);
  const double k = s_.raibert_gain >= 0.0 ? s_.raibert_gain
                                          : std::sqrt(std::max(com.z() - z_ground, 0.0) / g);
  Vector3 correction = k * (v_com - v_now);
  correction.z() = 0.0;
  const double n = correction.norm();
  if (n > s_.max_correction) correction *= s_.max_correction / n;
  Vector3 p = com + (D_td - D_now) + nominal + 0.5 * stance_duration() * v_td + correction;
  p.z() = z_ground;
  return p;
}

}  // namespace rodyn
