// Flat-output references of the multirotor (FlightReference): waypoints, figure eight.

#include <gtest/gtest.h>

#include "rodyn/aerial/multirotor/flight_reference.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {
namespace {

TEST(FlightReference, DerivativesMatchFiniteDifferences) {
  const FlightReference refs[] = {
      FlightReference::waypoints(Vector3(0, 0, 1), 0.0,
                                 {{2.0, Vector3(1, 0, 1), 0.5}, {5.0, Vector3(1, 2, 2), -0.5}}),
      FlightReference::figure_eight(Vector3(0, 0, 1), 1.5, 6.0, 0.3)};
  const double h = 1e-5;
  for (const FlightReference& ref : refs) {
    for (double t : {0.3, 1.7, 2.6, 4.1, 5.9}) {
      const FlatOutput f = ref.at(t), fp = ref.at(t + h), fm = ref.at(t - h);
      EXPECT_LT(((fp.r - fm.r) / (2 * h) - f.v).norm(), 1e-8);
      EXPECT_LT(((fp.v - fm.v) / (2 * h) - f.a).norm(), 1e-7);
      EXPECT_LT(((fp.a - fm.a) / (2 * h) - f.j).norm(), 1e-6);
      EXPECT_NEAR((fp.yaw - fm.yaw) / (2 * h), f.yaw_rate, 1e-8);
    }
  }
}

TEST(FlightReference, WaypointsAreReachedAtRestAndHeldAfter) {
  const FlightReference ref =
      FlightReference::waypoints(Vector3(0, 0, 0), 0.0,
                                 {{2.0, Vector3(1, 0, 1), 0.5}, {4.0, Vector3(1, 2, 2), -0.5}});
  for (double t : {2.0, 4.0, 9.0}) {
    const FlatOutput f = ref.at(t);
    EXPECT_LT(f.v.norm() + f.a.norm(), 1e-12) << t;
  }
  EXPECT_LT((ref.at(2.0).r - Vector3(1, 0, 1)).norm(), 1e-15);
  EXPECT_LT((ref.at(9.0).r - Vector3(1, 2, 2)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(ref.end_time(), 4.0);
  EXPECT_THROW(FlightReference::waypoints(Vector3::Zero(), 0,
                                          {{1.0, Vector3::Zero(), 0}, {1.0, Vector3::Zero(), 0}}),
               DomainError);
  EXPECT_THROW(FlightReference::figure_eight(Vector3::Zero(), 1.0, 0.0), DomainError);
}

}  // namespace
}  // namespace rodyn
