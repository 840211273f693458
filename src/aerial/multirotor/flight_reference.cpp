#include "rodyn/aerial/multirotor/flight_reference.hpp"

#include <cmath>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {


void check_finite(const Vector3& r, double yaw, const char* who) {
  if (!r.allFinite() || !std::isfinite(yaw))
    throw DomainError(std::string(who) + ": position and yaw must be finite");
}

}  // namespace

FlightReference FlightReference::hover(const Vector3& r, double yaw) {
  check_finite(r, yaw, "FlightReference::hover");
  FlightReference f;
  f.kind_ = Kind::Hover;
  f.r0_ = r;
  f.yaw0_ = yaw;
  return f;
}

FlightReference FlightReference::waypoints(const Vector3& r0, double yaw0,
                                           std::vector<Waypoint> wps) {
  check_finite(r0, yaw0, "FlightReference::waypoints");
  double t_prev = 0.0;
  for (std::size_t k = 0; k < wps.size(); ++k) {
    check_finite(wps[k].r, wps[k].yaw, "FlightReference::waypoints");
    if (!std::isfinite(wps[k].t) || !(wps[k].t > t_prev))
      throw DomainError("FlightReference::waypoints: waypoint " + std::to_string(k) + " time " +
                        std::to_string(wps[k].t) + " must exceed " + std::to_string(t_prev) + " s");
    t_prev = wps[k].t;
  }
  FlightReference f;
  f.kind_ = Kind::Waypoints;
  f.r0_ = r0;
  f.yaw0_ = yaw0;
  f.wps_ = std::move(wps);
  return f;
}

FlightReference FlightReference::figure_eight(const Vector3& center, double amplitude,
                                              double period, double yaw) {
  check_finite(center, yaw, "FlightReference::figure_eight");
  if (!(std::isfinite(amplitude) && amplitude >= 0.0))
    throw DomainError("FlightReference::figure_eight: amplitude must be >= 0");
  if (!(std::isfinite(period) && period > 0.0))
    throw DomainError("FlightReference::figure_eight: period must be positive");
  FlightReference f;
  f.kind_ = Kind::FigureEight;
  f.r0_ = center;
  f.yaw0_ = yaw;
  f.amplitude_ = amplitude;
  f.period_ = period;
  return f;
}

double FlightReference::end_time() const {
  switch (kind_) {
    case Kind::Hover: return 0.0;
    case Kind::Waypoints: return wps_.empty() ? 0.0 : wps_.back().t;
    case Kind::FigureEight: return period_;
  }
  return 0.0;
}

FlatOutput FlightReference::at(double t) const {
  t = std::max(0.0, t);
  FlatOutput f;
  switch (kind_) {
    case Kind::Hover:
      f.r = r0_;
      f.yaw = yaw0_;
      return f;
    case Kind::Waypoints: {
      Vector3 ra = r0_;
      double ya = yaw0_, ta = 0.0;
      for (const Waypoint& w : wps_) {
        if (t < w.t) return quintic_flat_output(ra, ya, w.r, w.yaw, w.t - ta, t - ta);
        ra = w.r;
        ya = w.yaw;
        ta = w.t;
      }
      f.r = ra;
      f.yaw = ya;
      return f;
    }
    case Kind::FigureEight: {
      const double A = amplitude_, W = 2.0 * kPi / period_;
      const double s1 = std::sin(W * t), c1 = std::cos(W * t);
      const double s2 = std::sin(2.0 * W * t), c2 = std::cos(2.0 * W * t);
      f.r = r0_ + Vector3(A * s1, 0.5 * A * s2, 0.0);
      f.v = Vector3(A * W * c1, A * W * c2, 0.0);
      f.a = Vector3(-A * W * W * s1, -2.0 * A * W * W * s2, 0.0);
      f.j = Vector3(-A * W * W * W * c1, -4.0 * A * W * W * W * c2, 0.0);
      f.yaw = yaw0_;
      return f;
    }
  }
  return f;
}

}  // namespace rodyn
