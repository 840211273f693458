#pragma once
// Random rotations/vectors and an elementwise closeness check for the math tests.

#include <gtest/gtest.h>

#include <random>

#include "rodyn/math/types.hpp"

namespace rodyn {
namespace test {
namespace math {

/// Seeded generator (STYLE.md §6: never Eigen::Random), reseeded at the start of every test
/// from the test's "suite.name", so that each test draws the same numbers in any order or filter.
std::mt19937& rng();
double uniform(double a, double b);
Vector3 random_vector(double a = -1.0, double b = 1.0);
Vector3 random_unit_vector();
/// Uniform on SO(3): a normalized 4-D Gaussian as a quaternion (Shoemake).
Matrix3 random_rotation();

/// Elementwise |a − b| ≤ atol + rtol·max(|a|, |b|) (RBDL IsClose), reporting the worst entry.
::testing::AssertionResult is_close(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double rtol,
                                    double atol);

}  // namespace math
}  // namespace test
}  // namespace rodyn
