#pragma once
/// Outcome of an aerial-vehicle run (multirotor or fixed wing): the run's (status, time,
/// statistics of the declared tracking errors, saturation time, figures: sim/run.hpp) and the
/// largest actuator command, so that `rodyn sim` and `rodyn demo` report robots and aircraft alike.

#include "rodyn/sim/run.hpp"

namespace rodyn {

struct FlightResult : RunResult {
  double max_actuator = 0.0;  ///< max rotor speed (rad/s) or max throttle (fixed wing)
};

}  // namespace rodyn
