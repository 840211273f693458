#include "rodyn/aerial/flight_result.hpp"

#include <cmath>

namespace rodyn {

TrackingStatistic ErrorAccumulator::statistic() const {
  TrackingStatistic s;
  s.name = name;
  s.rms = n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
  s.max_abs = max_abs;
  return s;
}

}  // namespace rodyn
