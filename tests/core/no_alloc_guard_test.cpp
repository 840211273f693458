#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>

#include <Eigen/Core>

#include "rodyn/core/check.hpp"
#include "support/no_alloc.hpp"

namespace rodyn {
namespace {

// The guard must see Eigen's allocations (std::malloc), not only operator new.
TEST(NoAllocGuard, DetectsEigenHeapAllocation) {
  EXPECT_NONFATAL_FAILURE(
      {
        const test::NoAllocGuard guard;
        Eigen::VectorXd x = Eigen::VectorXd::Ones(100);
        EXPECT_EQ(x.sum(), 100.0);
      },
      "heap allocation");
}

TEST(NoAllocGuard, DetectsOperatorNew) {
  EXPECT_NONFATAL_FAILURE(
      {
        const test::NoAllocGuard guard;
        auto* p = new int(3);
        EXPECT_EQ(*p, 3);
        delete p;
      },
      "heap allocation");
}

TEST(Check, SizeErrorSaysExpectedAndGot) {
  try {
    check_size("q", 6, 7);
    FAIL();
  } catch (const SizeError& e) {
    EXPECT_STREQ(e.what(), "q: expected 7, got 6");
  }
}

TEST(Check, NonFiniteValueIsADomainErrorWithItsIndex) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  x[2] = std::numeric_limits<double>::infinity();
  try {
    check_finite("u", x);
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("index 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rodyn
