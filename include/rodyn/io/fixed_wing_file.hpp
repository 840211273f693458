#pragma once
/// Fixed-wing parameter files (YAML): the aircraft of aerial/fixed_wing.hpp from a file.

#include <string>

#include "rodyn/aerial/fixed_wing/fixed_wing.hpp"
#include "rodyn/io/config_node.hpp"

namespace rodyn {

/// Aircraft from a parsed YAML tree with the layout of data/vehicles/aerosonde.yaml (name, mass,
/// inertia{Jx,Jy,Jz,Jxz}, gravity, air_density, geometry{...}, longitudinal{...},
/// lateral{...}, propulsion{...}, optional limits{delta_e_max_deg, delta_a_max_deg,
/// delta_r_max_deg, delta_t_min, delta_t_max}, optional initial_state{...}):
///   K_V = K_Q = 60 / (2π KV_rpm_per_V),  V_max = 3.7 V · cells
/// Ref: [Beard & McLain 2012, app. E]. Allocates.
/// @throws ParseError "FILE:LINE: FIELD: ..." for a missing, unknown or non-numeric field;
///         DomainError (check_fixed_wing) for a non-physical value, naming the field.
FixedWing fixed_wing_from_yaml(const ConfigNode& root);

/// Reads a YAML parameter file (fixed_wing_from_yaml on its content). Allocates.
/// @throws ParseError naming the file (unreadable, malformed, missing/unknown field); DomainError.
FixedWing load_fixed_wing(const std::string& path);

}  // namespace rodyn
