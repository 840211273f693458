#include "rodyn/aerial/fixed_wing/flight.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {

FixedWingState start_state(const FixedWingTrim& trim, double h0, double psi0) {
  FixedWingEulerState e = trim.state;
  e.N_p = Vector3(0.0, 0.0, -h0);
  e.Theta[2] = psi0;
  return to_quaternion_state(e);
}

}  // namespace

FixedWingFlight::FixedWingFlight(const FixedWing& aircraft, const FixedWingTrim& trim, double h0,
                                 double psi0, FixedWingControlMode mode,
                                 std::vector<AutopilotStep> steps, AutopilotGains gains,
                                 FixedWingFlightOptions options)
    : ac_(aircraft),
      trim_(trim),
      mode_(mode),
      steps_in_(std::move(steps)),
      options_(options),
      autopilot_(aircraft, trim, gains) {
  check_fixed_wing(ac_);
  if (!trim_.converged)
    throw DomainError("fixed-wing flight: the trim did not converge: " + trim_.message);
  check_run_options(options_, "FixedWingFlightOptions");
  if (!std::isfinite(h0) || !std::isfinite(psi0))
    throw DomainError("fixed-wing flight: initial altitude and heading must be finite");
  double t_prev = 0.0;
  for (std::size_t k = 0; k < steps_in_.size(); ++k) {
    const AutopilotStep& s = steps_in_[k];
    const std::string who = "fixed-wing flight: commands[" + std::to_string(k) + "]: ";
    if (!(std::isfinite(s.t) && s.t >= t_prev))
      throw DomainError(who + "time " + format_number(s.t) +
                        " must be >= " + format_number(t_prev) + " s");
    if (std::isinf(s.V_a) || std::isinf(s.h) || std::isinf(s.chi))
      throw DomainError(who + "values must be finite");
    if (!std::isnan(s.V_a) && !(s.V_a > 0.0)) throw DomainError(who + "airspeed must be positive");
    t_prev = s.t;
  }
  x_ = start_state(trim_, h0, psi0);
  cmd_.V_a = trim_.V_a;
  cmd_.h = h0;
  cmd_.chi = psi0;
  result_.settle_time = options_.settle_time;
  control();  // the command at the initial state (controls()); an autopilot error throws here
}

void FixedWingFlight::control() {
  update_command();
  if (mode_ == FixedWingControlMode::OpenLoop) u_ = trim_.controls;
  else u_ = autopilot_.compute(t_, x_, cmd_, options_.wind);
  max_dev_ = std::max(max_dev_, trim_deviation());
  result_.max_actuator = std::max(result_.max_actuator, u_.delta_t);
  prepared_ = true;
}

void FixedWingFlight::update_command() {
  while (next_step_ < steps_in_.size() && t_ >= steps_in_[next_step_].t - 1e-12) {
    const AutopilotStep& s = steps_in_[next_step_++];
    if (!std::isnan(s.V_a)) cmd_.V_a = s.V_a;
    if (!std::isnan(s.h)) cmd_.h = s.h;
    if (!std::isnan(s.chi)) cmd_.chi = s.chi;
  }
}

double FixedWingFlight::trim_deviation() const {
  const FixedWingEulerState e = to_euler_state(x_);
  const Vector12 d = fixed_wing_dynamics(ac_, e, u_, options_.wind).vector();
  const Vector12& s = trim_.xdot_star;
  double m = 0.0;
  for (int i = 2; i < 12; ++i) m = std::max(m, std::abs(d[i] - s[i]));  // not ṗ_n, ṗ_e
  return m;
}

RunStatus FixedWingFlight::fail(RunStatus s, const std::string& msg) {
  return result_.stop(s, t_, steps_, msg);
}

RunStatus FixedWingFlight::prepare() {
  if (result_.status != RunStatus::Running) return result_.status;
  if (prepared_) return RunStatus::Running;
  try {
    control();
  } catch (const DomainError& e) {
    return fail(RunStatus::ControllerError, e.what());
  }
  return RunStatus::Running;
}

bool FixedWingFlight::saturated() const {
  return std::abs(u_.delta_e) >= ac_.delta_e_max - 1e-12 ||
         std::abs(u_.delta_a) >= ac_.delta_a_max - 1e-12 ||
         std::abs(u_.delta_r) >= ac_.delta_r_max - 1e-12 || u_.delta_t <= ac_.delta_t_min + 1e-12 ||
         u_.delta_t >= ac_.delta_t_max - 1e-12;
}

RunStatus FixedWingFlight::advance() {
  if (result_.status != RunStatus::Running) return result_.status;
  if (!prepared_)
    return fail(RunStatus::Failed, "advance() without prepare(): no command at this state");
  prepared_ = false;
  try {
    fixed_wing_rk4_step(ac_, x_, u_, options_.dt, options_.wind);
  } catch (const DomainError& e) {
    return fail(RunStatus::Failed, e.what());
  }
  ++steps_;
  t_ += options_.dt;
  if (!x_.N_p.allFinite() || !x_.B_v.allFinite() || !x_.B_omega.allFinite() ||
      !x_.xi_NB.wxyz().allFinite())
    return fail(RunStatus::Diverged, "the flight state is not finite");
  if (altitude(x_) < options_.min_altitude)
    return fail(RunStatus::Diverged, "altitude " + format_number(altitude(x_)) + " m below " +
                                         format_number(options_.min_altitude) + " m (ground)");
  return RunStatus::Running;
}

std::vector<DiagnosticSpec> FixedWingFlight::diagnostic_specs() {
  return {{"altitude_error", DiagnosticKind::TrackingError, "m"},
          {"airspeed_error", DiagnosticKind::TrackingError, "m/s"},
          {"course_error", DiagnosticKind::TrackingError, "rad"}};
}

void FixedWingFlight::diagnostic_values(Eigen::VectorXd& values) {
  const AirData a = air_data(x_.B_v, x_.xi_NB.rotation_matrix(), options_.wind);
  values[0] = cmd_.h - altitude(x_);
  values[1] = cmd_.V_a - a.V_a;
  values[2] = wrap_angle(cmd_.chi - course_angle(x_));
}

std::vector<std::string> FixedWingFlight::columns() {
  return {"t",
          "r:x",
          "r:y",
          "r:z",
          "h",
          "V_a",
          "alpha",
          "beta",
          "rpy:roll",
          "rpy:pitch",
          "rpy:yaw",
          "chi",
          "w:p",
          "w:q",
          "w:r",
          "cmd:V_a",
          "cmd:h",
          "cmd:chi",
          "ctrl:delta_e",
          "ctrl:delta_a",
          "ctrl:delta_r",
          "ctrl:delta_t",
          "error:altitude",
          "error:airspeed",
          "error:course",
          "prop:Omega",
          "prop:thrust",
          "xdot_dev"};
}

void FixedWingFlight::fill_row(double* row) {
  const Matrix3 C = x_.xi_NB.rotation_matrix();
  const FixedWingForces f = fixed_wing_forces(ac_, x_.B_v, x_.B_omega, C, u_, options_.wind);
  const FixedWingEulerState e = to_euler_state(x_);
  const Vector3 w = world_from_ned(x_.N_p);
  int k = 0;
  row[k++] = t_;
  for (int i = 0; i < 3; ++i) row[k++] = w[i];
  row[k++] = altitude(x_);
  row[k++] = f.V_a;
  row[k++] = f.alpha;
  row[k++] = f.beta;
  for (int i = 0; i < 3; ++i) row[k++] = e.Theta[i];
  row[k++] = course_angle(x_);
  for (int i = 0; i < 3; ++i) row[k++] = x_.B_omega[i];
  row[k++] = cmd_.V_a;
  row[k++] = cmd_.h;
  row[k++] = cmd_.chi;
  row[k++] = u_.delta_e;
  row[k++] = u_.delta_a;
  row[k++] = u_.delta_r;
  row[k++] = u_.delta_t;
  row[k++] = cmd_.h - altitude(x_);
  row[k++] = cmd_.V_a - f.V_a;
  row[k++] = wrap_angle(cmd_.chi - course_angle(x_));
  row[k++] = f.Omega;
  row[k++] = f.T_p;
  row[k++] = trim_deviation();
}

FlightResult FixedWingFlight::run(Logger& log,
                                  const std::function<void(double, double)>& progress) {
  run_logged(*this, log, progress);
  result_.figures = {{"trim_alpha_deg", trim_.alpha * 180.0 / kPi, "deg"},
                     {"trim_delta_e_deg", trim_.controls.delta_e * 180.0 / kPi, "deg"},
                     {"trim_delta_t", trim_.controls.delta_t, ""},
                     {"final_altitude_m", altitude(x_), "m"}};
  if (mode_ == FixedWingControlMode::OpenLoop)  // the trim check; meaningless under commands
    result_.figures.push_back({"max_trim_derivative_deviation", max_dev_, ""});
  return result_;
}

}  // namespace rodyn
