#pragma once
/// rodyn::io umbrella header (link rodyn::io): scenario files for robots and aircraft, the
/// controller registry, aircraft and propeller files. The core (rodyn/rodyn.hpp, rodyn::rodyn)
/// needs none of it.

#include "rodyn/rodyn.hpp"
#include "rodyn/io/config_node.hpp"
#include "rodyn/io/controller_registry.hpp"
#include "rodyn/io/fixed_wing_file.hpp"
#include "rodyn/io/flight_scenario.hpp"
#include "rodyn/io/propeller_description.hpp"
#include "rodyn/io/scenario.hpp"
#include "rodyn/io/summary.hpp"
