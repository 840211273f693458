#include "rodyn/aerial/multirotor/flight.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/euler.hpp"

namespace rodyn {

MultirotorFlight::MultirotorFlight(const Multirotor& vehicle, FlightReference reference,
                                   PositionControlGains gains, std::vector<RotorFault> faults,
                                   MultirotorFlightOptions options)
    : vehicle_(vehicle),
      plant_(vehicle),
      model_c_(vehicle),
      ref_(std::move(reference)),
      gains_(gains),
      faults_(std::move(faults)),
      options_(options) {
  check_multirotor(vehicle_);
  check_run_options(options_, "MultirotorFlightOptions");
  for (std::size_t k = 0; k < faults_.size(); ++k) {
    const RotorFault& f = faults_[k];
    const std::string who = "multirotor flight: faults[" + std::to_string(k) + "]: ";
    if (f.rotor < 0 || f.rotor >= vehicle_.n)
      throw SizeError(who + "rotor " + std::to_string(f.rotor) + " outside [0, " +
                      std::to_string(vehicle_.n) + ")");
    if (!(f.efficiency >= 0.0 && f.efficiency <= 1.0))
      throw DomainError(who + "efficiency must be in [0, 1], got " + format_number(f.efficiency));
    if (!(std::isfinite(f.t) && f.t >= 0.0 && std::isfinite(f.detect_delay) &&
          f.detect_delay >= 0.0))
      throw DomainError(who + "time and detect_delay must be >= 0");
  }
  const FlatOutput r0 = ref_.at(0.0);
  MultirotorState x0(vehicle_, hover_rotor_speed(vehicle_));
  x0.r = r0.r;
  x0.xi = Quaternion::from_rotation_matrix(rotation_from_euler(EulerSequence::ZYX,
                                                               Vector3(r0.yaw, 0.0, 0.0)));
  x0.v = x0.xi.conjugate().rotate(r0.v);
  reset(x0);
}

void MultirotorFlight::reset(const MultirotorState& x0, double t0) {
  if (x0.omega.size() != vehicle_.n)
    throw SizeError("multirotor flight: initial rotor speeds have size " +
                    std::to_string(x0.omega.size()) + ", expected " + std::to_string(vehicle_.n));
  if (!x0.r.allFinite() || !x0.v.allFinite() || !x0.w.allFinite() || !x0.omega.allFinite() ||
      !x0.xi.wxyz().allFinite() || !std::isfinite(t0))
    throw DomainError("multirotor flight: initial state must be finite");
  x_ = x0;
  x_.xi = x0.xi.normalized();
  t_ = t0;
  steps_ = 0;
  prepared_ = false;
  plant_ = vehicle_;
  model_c_ = vehicle_;
  min_yaw_scale_ = min_rp_scale_ = 1.0;
  result_ = FlightResult();
  result_.settle_time = options_.settle_time;
  apply_faults();
  ref_now_ = ref_.at(t_);
  prepare();  // the command at the initial state (last_command())
}

void MultirotorFlight::apply_faults() {
  for (const RotorFault& f : faults_) {
    if (t_ >= f.t - 1e-12) plant_.efficiency[f.rotor] = f.efficiency;
    if (f.known && t_ >= f.t + f.detect_delay - 1e-12) model_c_.efficiency[f.rotor] = f.efficiency;
  }
}

RunStatus MultirotorFlight::prepare() {
  if (result_.status != RunStatus::Running) return result_.status;
  if (prepared_) return RunStatus::Running;
  cmd_ = position_control(model_c_, x_, ref_now_, gains_);
  const Allocation& a = cmd_.allocation;
  min_yaw_scale_ = std::min(min_yaw_scale_, a.yaw_scale);
  min_rp_scale_ = std::min(min_rp_scale_, a.roll_pitch_scale);
  result_.max_actuator = std::max(result_.max_actuator, a.omega.maxCoeff());
  prepared_ = true;
  return RunStatus::Running;
}

RunStatus MultirotorFlight::fail(RunStatus s, const std::string& msg) {
  return result_.stop(s, t_, steps_, msg);
}

RunStatus MultirotorFlight::advance() {
  if (result_.status != RunStatus::Running) return result_.status;
  if (!prepared_)
    return fail(RunStatus::Failed, "advance() without prepare(): no command at this state");
  prepared_ = false;
  multirotor_rk4_step(plant_, x_, cmd_.allocation.omega, options_.dt);
  ++steps_;
  t_ += options_.dt;
  ref_now_ = ref_.at(t_);  // the reference at the new state (prepare, log, diagnostics)
  if (!x_.r.allFinite() || !x_.v.allFinite() || !x_.w.allFinite() || !x_.xi.wxyz().allFinite())
    return fail(RunStatus::Diverged, "the flight state is not finite");
  apply_faults();
  const double e = (x_.r - ref_now_.r).norm();
  if (e > options_.max_position_error)
    return fail(RunStatus::Diverged, "position error " + format_number(e) + " m exceeds " +
                                         format_number(options_.max_position_error) +
                                         " m (vehicle lost)");
  return RunStatus::Running;
}

std::vector<DiagnosticSpec> MultirotorFlight::diagnostic_specs() {
  return {{"position_error", DiagnosticKind::TrackingError, "m"},
          {"yaw_error", DiagnosticKind::TrackingError, "rad"}};
}

void MultirotorFlight::diagnostic_values(Eigen::VectorXd& values) {
  values[0] = (x_.r - ref_now_.r).norm();
  values[1] = wrap_angle(euler_from_quat(EulerSequence::ZYX, x_.xi)[0] - ref_now_.yaw);
}

std::vector<std::string> MultirotorFlight::columns() {
  std::vector<std::string> c{
      "t",        "r:x", "r:y", "r:z", "v:x",   "v:y",   "v:z",   "rpy:roll", "rpy:pitch",
      "rpy:yaw",  "w:x", "w:y", "w:z", "ref:x", "ref:y", "ref:z", "ref:yaw",  "error:position",
      "error:yaw"};
  for (int i = 0; i < vehicle_.n; ++i) c.push_back("rotor:" + std::to_string(i));
  for (const char* s : {"wrench:T", "wrench:Mx", "wrench:My", "wrench:Mz", "alloc:saturated",
                        "alloc:yaw_scale", "alloc:roll_pitch_scale"})
    c.push_back(s);
  for (int i = 0; i < vehicle_.n; ++i) c.push_back("eta:" + std::to_string(i));
  return c;
}

void MultirotorFlight::fill_row(double* row) {
  int k = 0;
  row[k++] = t_;
  for (int i = 0; i < 3; ++i) row[k++] = x_.r[i];
  const Vector3 v = world_velocity(x_);
  for (int i = 0; i < 3; ++i) row[k++] = v[i];
  const Vector3 ypr = euler_from_quat(EulerSequence::ZYX, x_.xi);
  row[k++] = ypr[2];
  row[k++] = ypr[1];
  row[k++] = ypr[0];
  for (int i = 0; i < 3; ++i) row[k++] = x_.w[i];
  for (int i = 0; i < 3; ++i) row[k++] = ref_now_.r[i];
  row[k++] = ref_now_.yaw;
  row[k++] = (x_.r - ref_now_.r).norm();
  row[k++] = wrap_angle(ypr[0] - ref_now_.yaw);
  const Allocation& a = cmd_.allocation;
  for (int i = 0; i < vehicle_.n; ++i) row[k++] = a.omega[i];
  const Vector4 w = rotor_wrench(plant_, a.omega);
  for (int i = 0; i < 4; ++i) row[k++] = w[i];
  row[k++] = a.saturated ? 1.0 : 0.0;
  row[k++] = a.yaw_scale;
  row[k++] = a.roll_pitch_scale;
  for (int i = 0; i < vehicle_.n; ++i) row[k++] = plant_.efficiency[i];
}

FlightResult MultirotorFlight::run(Logger& log,
                                   const std::function<void(double, double)>& progress) {
  run_logged(*this, log, progress);
  result_.figures = {{"min_yaw_scale", min_yaw_scale_, ""},
                     {"min_roll_pitch_scale", min_rp_scale_, ""},
                     {"final_position_error_m", (x_.r - ref_now_.r).norm(), "m"}};
  return result_;
}

}  // namespace rodyn
