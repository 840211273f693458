// Statistics of declared diagnostics by kind (include/rodyn/sim/diagnostic_statistics.hpp).
#include "rodyn/sim/diagnostic_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace rodyn {

void DiagnosticStatistics::set_up(const std::vector<DiagnosticSpec>& specs, double settle_time) {
  specs_ = specs;
  settle_time_ = settle_time;
  tracked_.clear();
  flagged_.clear();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].kind == DiagnosticKind::TrackingError) tracked_.push_back(static_cast<int>(i));
    if (specs[i].kind == DiagnosticKind::Flag) flagged_.push_back(static_cast<int>(i));
  }
  sq_.assign(tracked_.size(), 0.0);
  max_.assign(tracked_.size(), 0.0);
  settled_sq_.assign(tracked_.size(), 0.0);
  settled_max_.assign(tracked_.size(), 0.0);
  active_time_.assign(flagged_.size(), 0.0);
  active_.assign(flagged_.size(), 0);
  n_ = settled_n_ = 0;
  has_prev_ = false;
}

void DiagnosticStatistics::sample(double t, const Eigen::Ref<const Eigen::VectorXd>& values) {
  const bool settled = t >= settle_time_ - 1e-12;
  for (std::size_t e = 0; e < tracked_.size(); ++e) {
    const double v = std::abs(values[tracked_[e]]);
    sq_[e] += v * v;
    max_[e] = std::max(max_[e], v);
    if (settled) {
      settled_sq_[e] += v * v;
      settled_max_[e] = std::max(settled_max_[e], v);
    }
  }
  if (!tracked_.empty()) {
    ++n_;
    if (settled) ++settled_n_;
  }
  // zero-order hold: a flag active at the previous sample was active until now
  for (std::size_t f = 0; f < flagged_.size(); ++f) {
    if (has_prev_ && active_[f]) active_time_[f] += t - t_prev_;
    active_[f] = values[flagged_[f]] > 0.0;
  }
  t_prev_ = t;
  has_prev_ = true;
}

std::vector<TrackingStatistic> DiagnosticStatistics::tracking() const {
  std::vector<TrackingStatistic> out;
  for (std::size_t e = 0; e < tracked_.size(); ++e) {
    const DiagnosticSpec& d = specs_[static_cast<std::size_t>(tracked_[e])];
    TrackingStatistic s;
    s.name = d.name;
    s.unit = d.unit;
    s.rms = n_ > 0 ? std::sqrt(sq_[e] / static_cast<double>(n_)) : 0.0;
    s.max_abs = max_[e];
    s.settled_rms = settled_n_ > 0 ? std::sqrt(settled_sq_[e] / static_cast<double>(settled_n_))
                                   : 0.0;
    s.settled_max_abs = settled_max_[e];
    out.push_back(s);
  }
  return out;
}

std::vector<FlagStatistic> DiagnosticStatistics::flags() const {
  std::vector<FlagStatistic> out;
  for (std::size_t f = 0; f < flagged_.size(); ++f)
    out.push_back({specs_[static_cast<std::size_t>(flagged_[f])].name, active_time_[f]});
  return out;
}

}  // namespace rodyn
