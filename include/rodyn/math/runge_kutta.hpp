#pragma once
/// The classical Runge–Kutta step on a vector space, the one RK4 of rodyn's vector-space
/// ODEs (aircraft states, local coordinates of a rotation). Configurations on a manifold with
/// a free-flyer use the Lie-group scheme of sim/integrator.hpp instead.
///   k₁ = f(x), k₂ = f(x + h/2 k₁), k₃ = f(x + h/2 k₂), k₄ = f(x + h k₃)
///   x⁺ = x + h/6 (k₁ + 2 k₂ + 2 k₃ + k₄)                                       (error O(h⁵))
/// Ref: [Hairer, Nørsett, Wanner: Solving ODEs I, II.1].

namespace rodyn {

/// One RK4 step of ẋ = f(x) from x over h. `Vector` is an Eigen vector type: no heap
/// allocation for fixed-size or bounded (MaxRows) vectors; f(x) returns ẋ of the same type.
template <class Vector, class Rhs>
Vector rk4_step(const Rhs& f, const Vector& x, double h) {
  const Vector k1 = f(x);
  const Vector k2 = f(Vector(x + (0.5 * h) * k1));
  const Vector k3 = f(Vector(x + (0.5 * h) * k2));
  const Vector k4 = f(Vector(x + h * k3));
  return Vector(x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

}  // namespace rodyn
