#pragma once
/// Irregularities of a robot description that a load accepts and reports (docs/model.md,
/// "Loading policy"): what real, published URDFs contain and what Pinocchio also computes on.

#include <string>

namespace rodyn {

/// Class of a model warning, one per link at most.
///   NegativeMass         m < 0
///   PlaceholderInertia   a stand-in value rather than a measured one: all six tensor entries
///                        equal and non-zero (rank one, e.g. 1e-6 everywhere), or 0 < m < 1e-5 kg
///   NonPositiveMoment    a principal moment λ₁ of Θ_C negative, or zero while m > 0 (point
///                        mass, thin rod)
///   TriangleInequality   λ₃ > λ₁ + λ₂ (no mass distribution has these moments), by x %
///   MasslessBody         zero mass on a moving body (after merging fixed links): a connector link
///                        between joints, or, with a massless subtree, a singular M at its joint
enum class ModelWarningKind {
  NegativeMass,
  PlaceholderInertia,
  NonPositiveMoment,
  TriangleInequality,
  MasslessBody
};

/// "negative_mass", "placeholder_inertia", "non_positive_moment", "triangle_inequality",
/// "massless_body".
const char* to_string(ModelWarningKind kind);

/// One accepted irregularity: its class, the URDF link it concerns and a message that names
/// the link and the values ("link 'x': ...").
struct ModelWarning {
  ModelWarningKind kind = ModelWarningKind::TriangleInequality;
  std::string link;
  std::string message;
};

}  // namespace rodyn
