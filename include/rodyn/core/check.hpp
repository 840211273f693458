#pragma once
/// Argument checks used at public entry points (always on, also in Release).

#include <Eigen/Core>
#include <string>

#include "rodyn/core/error.hpp"

namespace rodyn {

/// Throws SizeError "<what>: expected <expected>, got <got>" when the sizes differ.
void check_size(const char* what, Eigen::Index got, Eigen::Index expected);

/// Throws DomainError "<what>: non-finite value at index i" unless every entry is finite.
void check_finite(const char* what, const Eigen::Ref<const Eigen::MatrixXd>& x);

/// Throws DomainError "WHAT: expected a finite value >= 0, got X" unless 0 ≤ x < ∞.
void check_nonnegative(const std::string& what, double x);

/// check_size + check_finite for a vector argument.
inline void check_vector(const char* what, const Eigen::Ref<const Eigen::VectorXd>& x,
                         Eigen::Index expected) {
  check_size(what, x.size(), expected);
  check_finite(what, x);
}

}  // namespace rodyn

/// Internal invariant: throws rodyn::InternalError naming the condition and location.
#define RODYN_DEMAND(cond)                                                                     \
  do {                                                                                         \
    if (!(cond))                                                                               \
      throw ::rodyn::InternalError(std::string("internal invariant failed: ") + #cond + " (" + \
                                   __FILE__ + ":" + std::to_string(__LINE__) + ")");           \
  } while (0)
