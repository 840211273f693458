#include "rodyn/aerial/multirotor_flight.hpp"

#include <cmath>
#include <string>

#include "aerial/internal/flight_loop.hpp"
#include "rodyn/core/error.hpp"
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
  if (!(std::isfinite(options_.dt) && options_.dt > 0.0))
    throw DomainError("multirotor flight: dt must be positive, got " + flight::format_number(options_.dt));
  if (!(std::isfinite(options_.duration) && options_.duration >= 0.0))
    throw DomainError("multirotor flight: duration must be >= 0, got " + flight::format_number(options_.duration));
  if (options_.log_every < 1) throw DomainError("multirotor flight: log_every must be >= 1");
  for (std::size_t k = 0; k < faults_.size(); ++k) {
    const RotorFault& f = faults_[k];
    const std::string who = "multirotor flight: faults[" + std::to_string(k) + "]: ";
    if (f.rotor < 0 || f.rotor >= vehicle_.n)
      throw SizeError(who + "rotor " + std::to_string(f.rotor) + " outside [0, " +
                      std::to_string(vehicle_.n) + ")");
    if (!(f.efficiency >= 0.0 && f.efficiency <= 1.0))
      throw DomainError(who + "efficiency must be in [0, 1], got " + flight::format_number(f.efficiency));
    if (!(std::isfinite(f.t) && f.t >= 0.0 && std::isfinite(f.detect_delay) &&
          f.detect_delay >= 0.0))
      throw DomainError(who + "time and detect_delay must be >= 0");
  }
  e_pos_.name = "error_position";
  e_yaw_.name = "error_yaw";
  const FlatOutput r0 = ref_.at(0.0);
  MultirotorState x0(vehicle_, hover_rotor_speed(vehicle_));
  x0.r = r0.r;
  x0.xi = Quaternion::from_rotation_matrix(
      rotation_from_euler(EulerSequence::ZYX, Vector3(r0.yaw, 0.0, 0.0)));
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
  plant_ = vehicle_;
  model_c_ = vehicle_;
  e_pos_.sum_sq = e_pos_.max_abs = 0.0;
  e_pos_.n = 0;
  e_yaw_.sum_sq = e_yaw_.max_abs = 0.0;
  e_yaw_.n = 0;
  min_yaw_scale_ = min_rp_scale_ = 1.0;
  result_ = FlightResult();
  result_.settle_time = options_.settle_time;
  apply_faults();
  control();
}

void MultirotorFlight::apply_faults() {
  for (const RotorFault& f : faults_) {
    if (t_ >= f.t - 1e-12) plant_.efficiency[f.rotor] = f.efficiency;
    if (f.known && t_ >= f.t + f.detect_delay - 1e-12) model_c_.efficiency[f.rotor] = f.efficiency;
  }
}

SimulationStatus MultirotorFlight::control() {
  ref_now_ = ref_.at(t_);
  cmd_ = position_control(model_c_, x_, ref_now_, gains_);
  return SimulationStatus::Running;
}

SimulationStatus MultirotorFlight::fail(SimulationStatus s, const std::string& msg) {
  result_.status = s;
  result_.message = "t = " + flight::format_number(t_) + " s (step " + std::to_string(steps_) + "): " + msg;
  return s;
}

SimulationStatus MultirotorFlight::step() {
  if (result_.status != SimulationStatus::Running) return result_.status;
  const double dt = options_.dt;
  const Allocation& a = cmd_.allocation;
  if (a.saturated) result_.saturation_time += dt;
  min_yaw_scale_ = std::min(min_yaw_scale_, a.yaw_scale);
  min_rp_scale_ = std::min(min_rp_scale_, a.roll_pitch_scale);
  result_.max_actuator = std::max(result_.max_actuator, a.omega.maxCoeff());
  multirotor_rk4_step(plant_, x_, a.omega, dt);
  ++steps_;
  t_ += dt;
  if (!x_.r.allFinite() || !x_.v.allFinite() || !x_.w.allFinite() || !x_.xi.wxyz().allFinite())
    return fail(SimulationStatus::Diverged, "the flight state is not finite");
  apply_faults();
  control();
  const double e = (x_.r - ref_now_.r).norm();
  const double rpy_yaw = euler_from_quat(EulerSequence::ZYX, x_.xi)[0];
  if (t_ >= options_.settle_time - 1e-12) {
    e_pos_.add(e);
    e_yaw_.add(wrap_angle(rpy_yaw - ref_now_.yaw));
  }
  if (e > options_.max_position_error)
    return fail(SimulationStatus::Diverged, "position error " + flight::format_number(e) + " m exceeds " +
                                                flight::format_number(options_.max_position_error) +
                                                " m (vehicle lost)");
  return SimulationStatus::Running;
}

std::vector<std::string> MultirotorFlight::columns() const {
  std::vector<std::string> c{"t",        "r:x",       "r:y",       "r:z",      "v:x",
                             "v:y",      "v:z",       "rpy:roll",  "rpy:pitch", "rpy:yaw",
                             "w:x",      "w:y",       "w:z",       "ref:x",    "ref:y",
                             "ref:z",    "ref:yaw",   "error:position", "error:yaw"};
  for (int i = 0; i < vehicle_.n; ++i) c.push_back("rotor:" + std::to_string(i));
  for (const char* s : {"wrench:T", "wrench:Mx", "wrench:My", "wrench:Mz", "alloc:saturated",
                        "alloc:yaw_scale", "alloc:roll_pitch_scale"})
    c.push_back(s);
  for (int i = 0; i < vehicle_.n; ++i) c.push_back("eta:" + std::to_string(i));
  return c;
}

void MultirotorFlight::fill_row(double* row) const {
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

FlightResult MultirotorFlight::run(Logger& log, const std::function<void(double, double)>& progress) {
  flight::run_logged(
      log, columns(), options_.duration, options_.dt, options_.log_every, [this] { return step(); },
      [this] { return steps_; }, [this] { return t_; }, [this](double* row) { fill_row(row); },
      progress, result_);
  result_.tracking = {e_pos_.statistic(), e_yaw_.statistic()};
  result_.figures = {{"min_yaw_scale", min_yaw_scale_},
                     {"min_roll_pitch_scale", min_rp_scale_},
                     {"final_position_error_m", (x_.r - ref_now_.r).norm()}};
  return result_;
}

}  // namespace rodyn
