#pragma once
/// Fixed-wing autopilot by successive loop closure (Beard ch. 6): inner roll, pitch and
/// sideslip loops, outer course, altitude and airspeed loops.
///   roll      δ_a = δ_a* + k_pφ (φ_c − φ) − k_dφ p                         (6.1)
///   course    φ_c = φ* + k_pχ (χ_c − χ) + k_iχ ∫(χ_c − χ),  |φ_c| ≤ φ_max   (6.2)
///   sideslip  δ_r = δ_r* − k_pβ β − k_iβ ∫β                                  (6.3)
///   pitch     δ_e = δ_e* + k_pθ (θ_c − θ) − k_dθ q                          (6.4)
///   altitude  θ_c = θ* + k_ph (h_c − h − T_ḣ ḣ) + k_ih ∫(h_c − h),  |θ_c − θ*| ≤ Δθ_max (6.5)
///             (climb/descend zone: outside |h_c − h| < h_zone the integrator is frozen, so a
///             large step is flown at the pitch limit and the integral only trims the hold;
///             the climb-rate term T_ḣ ḣ damps the flight-path lag behind θ (the phugoid),
///             which Beard's PI altitude loop leaves undamped: without it a 10 m step
///             overshoots 25% with the default Δθ_max)
///   airspeed  δ_t = δ_t* + k_pV (V_c − V_a) + k_iV ∫(V_c − V_a),  δ_t ∈ [0, 1]  (6.6)
/// The surfaces are saturated at the aircraft's limits. Anti-windup: an integrator is frozen
/// while its loop's output is saturated and pushing further into the limit (conditional
/// integration), and each integral term is clamped to the loop's output range.
/// Transfer-function coefficients at the trim (Beard eq. 5.23–5.30, 5.36–5.41, 5.45):
///   a_φ1 = −q̄ S b C_p_p b/(2V_a),  a_φ2 = q̄ S b C_p_δa,   C_p_x = Γ3 C_ℓ_x + Γ4 C_n_x,
///   a_β1 = −ρ V_a S C_Y_β/(2m),    a_β2 = ρ V_a S C_Y_δr/(2m),
///   a_θ1 = −ρV_a²cS C_m_q c/(2Jy · 2V_a),  a_θ2 = −ρV_a²cS C_m_α/(2Jy),
///   a_θ3 = ρV_a²cS C_m_δe/(2Jy),  q̄ = ½ρV_a²
///   a_V1 = −∂V̇_a/∂V_a,  a_V2 = ∂V̇_a/∂δ_t, V̇_a = (T_p − D)/m − g sin γ along the trim
///   (central differences of the propeller/drag model: the supplement's propeller has no
///   closed-form a_V coefficients)
/// Gains from bandwidths ω_n and damping ζ (second-order pole placement, Beard ch. 6):
///   k_pφ = ω_φ²/a_φ2, k_dφ = (2ζ_φω_φ − a_φ1)/a_φ2;  ω_χ = ω_φ/W_χ, k_pχ = 2ζ_χω_χV_g/g,
///   k_iχ = ω_χ²V_g/g;  k_pβ = (2ζ_βω_β − a_β1)/a_β2, k_iβ = ω_β²/a_β2;
///   k_pθ = (ω_θ² − a_θ2)/a_θ3, k_dθ = (2ζ_θω_θ − a_θ1)/a_θ3, K_θDC = k_pθa_θ3/(a_θ2 + k_pθa_θ3);
///   ω_h = ω_θ/W_h, k_ph = 2ζ_hω_h/(K_θss V_a), k_ih = ω_h²/(K_θss V_a), where rodyn uses
///   the DC gain K_θss of the pitch loop closed on the linearized longitudinal model (u held)
///   instead of Beard's K_θDC (which ignores the α dynamics: 0.31 vs 1.0 for the Aerosonde,
///   and its 3× too high k_ph gave a 25% overshoot on a 10 m step);
///   k_pV = (2ζ_Vω_V − a_V1)/a_V2, k_iV = ω_V²/a_V2
/// Ref: [Beard & McLain 2012, ch. 5.4, 6.1–6.5].

#include "rodyn/aerial/fixed_wing/trim.hpp"

namespace rodyn {

/// Design parameters (documented defaults; tuned on the Aerosonde at 25 m/s).
struct AutopilotGains {
  double omega_phi = 8.0;     ///< roll-loop bandwidth ω_φ (rad/s)
  double zeta_phi = 0.8;      ///< roll-loop damping
  double W_chi = 10.0;        ///< course/roll bandwidth separation (ω_χ = ω_φ / W_χ)
  double zeta_chi = 1.0;      ///< course-loop damping
  double omega_beta = 1.0;    ///< sideslip-loop bandwidth (rad/s)
  double zeta_beta = 0.9;     ///< sideslip-loop damping
  double omega_theta = 12.0;  ///< pitch-loop bandwidth ω_θ (rad/s)
  double zeta_theta = 0.8;    ///< pitch-loop damping
  double W_h = 20.0;          ///< altitude/pitch bandwidth separation (ω_h = ω_θ / W_h)
  double zeta_h = 2.0;   ///< altitude-loop damping (2: 5.6 % overshoot for a 10 m step, Aerosonde)
  double omega_V = 1.0;  ///< airspeed-loop bandwidth (rad/s)
  double zeta_V = 1.0;   ///< airspeed-loop damping
  double phi_max = 0.5235987755982988;     ///< |φ_c| ≤ 30° (rad)
  double dtheta_max = 0.2617993877991494;  ///< |θ_c − θ*| ≤ 15° (rad)
  double T_hdot = 0.5;  ///< climb-rate damping (s): θ_c gets −k_ph T_ḣ ḣ (0 = Beard's PI loop)
  double h_zone =
      1.0;  ///< altitude-hold zone (m): the altitude integrator runs for |h_c − h| < h_zone
};

/// Commanded airspeed (m/s), altitude h = −p_d (m) and course χ (rad, from north, clockwise).
struct AutopilotCommand {
  double V_a = 25.0;
  double h = 100.0;
  double chi = 0.0;
};

/// Transfer-function coefficients at the trim (header equations).
struct AutopilotModel {
  double a_phi1 = 0.0, a_phi2 = 0.0;
  double a_beta1 = 0.0, a_beta2 = 0.0;
  double a_theta1 = 0.0, a_theta2 = 0.0, a_theta3 = 0.0;
  double a_V1 = 0.0, a_V2 = 0.0;
  double K_theta_DC = 0.0;  ///< DC gain of the closed pitch loop, Beard's formula (reported)
  double K_theta_ss = 0.0;  ///< DC gain of the closed pitch loop on the linearized model (used)
};

/// Loop gains (header equations).
struct AutopilotLoopGains {
  double kp_phi = 0.0, kd_phi = 0.0;
  double kp_chi = 0.0, ki_chi = 0.0;
  double kp_beta = 0.0, ki_beta = 0.0;
  double kp_theta = 0.0, kd_theta = 0.0;
  double kp_h = 0.0, ki_h = 0.0;
  double kp_V = 0.0, ki_V = 0.0;
};

/// The transfer-function coefficients of the aircraft at a trim (header equations).
/// Ref: [Beard & McLain 2012, ch. 5.4]. No heap allocation.
AutopilotModel autopilot_model(const FixedWing& aircraft, const FixedWingTrim& trim);

/// Successive-loop-closure autopilot (header equations). Holds integrator states; one instance
/// per aircraft being flown. compute() does not allocate.
class FixedWingAutopilot {
 public:
  /// Designs the gains from the aircraft at the trim (header equations).
  /// @throws DomainError if the trim did not converge, a design parameter is not positive, or
  ///         a transfer-function coefficient that a gain divides by is zero ("a_phi2" ...).
  FixedWingAutopilot(const FixedWing& aircraft, const FixedWingTrim& trim,
                     const AutopilotGains& gains = {});

  /// Control at time t (s) for the measured state and the command. The air data uses
  /// `wind` (default: still air); the course is that of the ground velocity. The first call
  /// (or the first after reset) only initializes the integrators' clock.
  ///   δ = (δ_e, δ_a, δ_r, δ_t) from (6.1)–(6.6), saturated
  /// Ref: this header. No heap allocation.
  /// @throws DomainError for a non-finite command, t earlier than the previous call, or V_a = 0.
  FixedWingControls compute(double t, const FixedWingState& x, const AutopilotCommand& cmd,
                            const FixedWingWind& wind = {});

  /// Clears the integrators and the clock.
  void reset();

  const AutopilotModel& model() const { return model_; }
  const AutopilotLoopGains& loop_gains() const { return k_; }
  double phi_c() const { return phi_c_; }      ///< last commanded roll (rad)
  double theta_c() const { return theta_c_; }  ///< last commanded pitch (rad)

 private:
  FixedWing ac_;
  FixedWingTrim trim_;
  AutopilotGains design_;
  AutopilotModel model_;
  AutopilotLoopGains k_;
  bool started_ = false;
  double t_prev_ = 0.0;
  double I_chi_ = 0.0, I_beta_ = 0.0, I_h_ = 0.0, I_V_ = 0.0;  // integrals of the errors
  double e_chi_prev_ = 0.0, e_beta_prev_ = 0.0, e_h_prev_ = 0.0, e_V_prev_ = 0.0;
  double phi_c_ = 0.0, theta_c_ = 0.0;
};

}  // namespace rodyn
