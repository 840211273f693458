#pragma once
// Blade-geometry helpers shared by the axial BEMT (bemt.cpp) and the forward-flight blade
// element model (bemt_forward.cpp): validation and linear interpolation of the stations.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rodyn/aerial/rotor/bemt.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace blade {

inline void check_basic(double R, double r_hub, int B) {
  if (!(R > 0.0) || !std::isfinite(R)) throw DomainError("R: must be finite and > 0");
  if (!(r_hub >= 0.0) || !(r_hub < R)) throw DomainError("r_hub: must lie in [0, R)");
  if (B < 1) throw DomainError("B: blade count must be >= 1, got " + std::to_string(B));
}

inline void check_geometry(const RotorGeometry& g) {
  check_basic(g.R, g.r_hub, g.B);
  const std::size_t n = g.r.size();
  if (n == 0 || g.chord.size() != n || g.twist.size() != n)
    throw DomainError("RotorGeometry: r, chord, twist must be non-empty and of equal size");
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(g.r[k]) || !std::isfinite(g.twist[k]) || !std::isfinite(g.chord[k]))
      throw DomainError("RotorGeometry: station " + std::to_string(k) + " not finite");
    if (!(g.chord[k] > 0.0))
      throw DomainError("RotorGeometry: chord[" + std::to_string(k) + "] must be > 0");
    if (k > 0 && !(g.r[k] > g.r[k - 1]))
      throw DomainError("RotorGeometry: stations r must be strictly increasing");
  }
}

inline double interp(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  const std::size_t k = static_cast<std::size_t>(it - x.begin());
  const double t = (xq - x[k - 1]) / (x[k] - x[k - 1]);
  return (1.0 - t) * y[k - 1] + t * y[k];
}

}  // namespace blade
}  // namespace rodyn
