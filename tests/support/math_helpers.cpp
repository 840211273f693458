#include "support/math_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "rodyn/math/quaternion.hpp"

namespace rodyn {
namespace test {
namespace math {

std::mt19937& rng() {
  static std::mt19937 g;
  static const ::testing::TestInfo* current = nullptr;
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info != current) {
    current = info;
    std::uint32_t h = 2166136261u;  // FNV-1a of "suite.name"
    for (const char* s : {info ? info->test_suite_name() : "", ".", info ? info->name() : ""})
      for (; *s; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 16777619u;
    g.seed(h);
  }
  return g;
}

double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng()); }

Vector3 random_vector(double a, double b) { return {uniform(a, b), uniform(a, b), uniform(a, b)}; }

Vector3 random_unit_vector() {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector3 v;
  do v = Vector3(n(rng()), n(rng()), n(rng()));
  while (v.norm() < 1e-3);
  return v.normalized();
}

Matrix3 random_rotation() {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector4d q(n(rng()), n(rng()), n(rng()), n(rng()));
  q.normalize();
  return Quaternion(q).rotation_matrix();
}

::testing::AssertionResult is_close(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double rtol,
                                    double atol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure()
           << "shape " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x" << b.cols();
  double worst = 0.0;
  Eigen::Index wi = 0, wj = 0;
  bool ok = true;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const double e = std::abs(a(i, j) - b(i, j));
      const double lim = atol + rtol * std::max(std::abs(a(i, j)), std::abs(b(i, j)));
      if (!(e <= lim)) ok = false;
      if (!(e <= worst)) {
        worst = e;
        wi = i;
        wj = j;
      }
    }
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max error " << worst << " at (" << wi << "," << wj << ")\n a =\n"
         << a << "\n b =\n"
         << b;
}

}  // namespace math
}  // namespace test
}  // namespace rodyn
