#pragma once
/// Forward-mode automatic differentiation: dual numbers a + b ε with ε² = 0.
/// For clarity-first reference code only (dynamics/reference/), never on a hot path.
///   f(a + b ε) = f(a) + f'(a) b ε
/// Nesting Dual<Dual<double>> gives mixed second derivatives (used by the Lagrange
/// cross-check: velocities as directional derivatives, ∂M/∂q as a second direction).
/// Ref: [Griewank & Walther 2008, ch. 3].

#include <cmath>

namespace rodyn {

template <typename T>
struct Dual {
  T a{};  ///< value
  T b{};  ///< derivative (coefficient of ε)

  Dual() = default;
  Dual(double value) : a(value), b(0.0) {}  // NOLINT: implicit, constants enter expressions
  Dual(const T& value, const T& derivative) : a(value), b(derivative) {}

  Dual& operator+=(const Dual& o) {
    a += o.a;
    b += o.b;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    a -= o.a;
    b -= o.b;
    return *this;
  }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  friend Dual operator+(const Dual& x, const Dual& y) { return {x.a + y.a, x.b + y.b}; }
  friend Dual operator-(const Dual& x, const Dual& y) { return {x.a - y.a, x.b - y.b}; }
  friend Dual operator-(const Dual& x) { return {-x.a, -x.b}; }
  /// (a + b ε)(c + d ε) = ac + (ad + bc) ε
  friend Dual operator*(const Dual& x, const Dual& y) { return {x.a * y.a, x.a * y.b + x.b * y.a}; }
  /// (a + b ε)/(c + d ε) = a/c + (b c − a d)/c² ε
  friend Dual operator/(const Dual& x, const Dual& y) {
    return {x.a / y.a, (x.b * y.a - x.a * y.b) / (y.a * y.a)};
  }
};

/// sin(a + b ε) = sin a + b cos a ε
template <typename T>
Dual<T> sin(const Dual<T>& x) {
  using std::cos;
  using std::sin;
  return {sin(x.a), cos(x.a) * x.b};
}
/// cos(a + b ε) = cos a − b sin a ε
template <typename T>
Dual<T> cos(const Dual<T>& x) {
  using std::cos;
  using std::sin;
  return {cos(x.a), -(sin(x.a) * x.b)};
}
/// √(a + b ε) = √a + b/(2√a) ε  (a > 0)
template <typename T>
Dual<T> sqrt(const Dual<T>& x) {
  using std::sqrt;
  const T s = sqrt(x.a);
  return {s, x.b / (2.0 * s)};
}

/// Value part of a (possibly nested) dual number, down to double.
inline double value_of(double x) { return x; }
template <typename T>
double value_of(const Dual<T>& x) {
  return value_of(x.a);
}

}  // namespace rodyn
