#pragma once
/// A propeller description file (YAML): blade geometry, 2-D airfoil, BEMT options and air
/// density — what `rodyn prop` reads. Format (angles in degrees, lengths in m):
///   name: ten_inch
///   radius: 0.127            # R
///   hub_radius: 0.0127       # r_hub
///   blades: 2                # B
///   blade:                   # either linear (root → tip) ...
///     chord: [0.025, 0.012]
///     twist_deg: [28.0, 9.0]
///   # ... or stations: {r: [...], chord: [...], twist_deg: [...]}
///   airfoil: {lift_slope: 5.7, alpha0_deg: -2, cd0: 0.012, cd2: 1.0, alpha_dmin_deg: 0,
///             alpha_stall_deg: 14, stall: saturate | flat_plate | none}
///   bemt: {n_annuli: 60, tip_loss: true}
///   air_density: 1.225
/// Ref: bemt.hpp.

#include <string>

#include "rodyn/aerial/rotor/bemt.hpp"
#include "rodyn/io/config_node.hpp"

namespace rodyn {

struct PropellerDescription {
  std::string name;
  RotorGeometry geometry;
  Airfoil airfoil;
  BemtOptions options;
  double air_density = kAirDensity;
};

/// Parses a description; errors are ParseError naming file:line:field (unknown keys too),
/// geometry errors (DomainError of the BEMT checks) are reported on the `blade` field.
PropellerDescription parse_propeller(const ConfigNode& root, const std::string& source);

/// Reads and parses a description file.
PropellerDescription load_propeller(const std::string& path);

}  // namespace rodyn
