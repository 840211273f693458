#include <gtest/gtest.h>

#include <cmath>

#include "rodyn/aerial/rotor/propeller.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"

namespace rodyn {
namespace {


TEST(Propeller, CoefficientFormsMatchLectureDefinitions) {
  const double R = 0.12, w = 800.0, rho = 1.1, CT = 0.02, CQ = 0.002;
  const double A = kPi * R * R;
  EXPECT_NEAR(disk_area(R), A, 1e-15);
  EXPECT_NEAR(rotor_thrust(CT, w, R, rho), rho / 2 * A * CT * w * w * R * R, 1e-12);
  EXPECT_NEAR(rotor_torque(CQ, w, R, rho), rho / 2 * A * CQ * w * w * R * R * R, 1e-12);
  EXPECT_NEAR(rotor_power(CQ, w, R, rho), rotor_torque(CQ, w, R, rho) * w, 1e-10);
  // Hub force is a force: no trailing R (the notes' extra R_p is a typo).
  EXPECT_NEAR(hub_force(0.001, w, R, rho), rho / 2 * A * 0.001 * w * w * R * R, 1e-12);
  EXPECT_NEAR(rolling_moment(0.001, w, R, rho), hub_force(0.001, w, R, rho) * R, 1e-12);
  EXPECT_NEAR(thrust_coefficient(rotor_thrust(CT, w, R, rho), w, R, rho), CT, 1e-15);
  EXPECT_NEAR(torque_coefficient(rotor_torque(CQ, w, R, rho), w, R, rho), CQ, 1e-15);
  EXPECT_NEAR(advance_ratio(10.0, w, R), 10.0 / (w * R), 1e-15);
  EXPECT_NEAR(propeller_advance_ratio(10.0, w, R), kPi * advance_ratio(10.0, w, R), 1e-14);
}

TEST(Propeller, CoefficientConversionsRoundTripAndGiveTheSameForces) {
  const double R = 0.127, w = 1000.0, rho = kAirDensity, CT = 0.03, CQ = 0.003;
  const double n = w / (2 * kPi), D = 2 * R;
  const double Ct = propeller_ct_from_lecture(CT), Cq = propeller_cq_from_lecture(CQ);
  const double Cp = propeller_cp_from_lecture(CQ);
  const double T = rotor_thrust(CT, w, R, rho), Q = rotor_torque(CQ, w, R, rho);
  EXPECT_NEAR(Ct * rho * n * n * std::pow(D, 4), T, 1e-12 * T);
  EXPECT_NEAR(Cq * rho * n * n * std::pow(D, 5), Q, 1e-12 * Q);
  EXPECT_NEAR(Cp * rho * n * n * n * std::pow(D, 5), rotor_power(CQ, w, R, rho), 1e-12 * Q * w);
  EXPECT_NEAR(lecture_ct_from_propeller(Ct), CT, 1e-16);
  EXPECT_NEAR(lecture_cq_from_propeller(Cq), CQ, 1e-17);
  EXPECT_NEAR(lecture_cq_from_propeller_cp(Cp), CQ, 1e-17);
  EXPECT_NEAR(lecture_ct_from_helicopter(helicopter_ct_from_lecture(CT)), CT, 1e-17);
  // Helicopter convention T = ρ A C_T' (ωR)².
  EXPECT_NEAR(rho * kPi * R * R * helicopter_ct_from_lecture(CT) * w * w * R * R, T, 1e-12 * T);
}

TEST(Propeller, MomentumTheoryHoverMatchesHandNumbersFor1p5kgQuad) {
  // 1.5 kg quad, 4 rotors, R = 0.1 m, ρ = 1.225: T = 3.67875 N per rotor, A = 0.0314159 m²,
  // v_h = √(T/(2ρA)) = 6.91341 m/s, P = T v_h = 25.4327 W per rotor, 101.731 W total.
  const double T = 1.5 * 9.81 / 4, R = 0.1;
  EXPECT_NEAR(hover_induced_velocity(T, R), 6.91340754, 1e-7);
  EXPECT_NEAR(ideal_hover_power(T, R), 25.4326980, 1e-6);
  EXPECT_NEAR(ideal_vehicle_hover_power(1.5, 4, R), 101.730792, 1e-5);
  EXPECT_NEAR(ideal_vehicle_hover_power(1.5, 4, R),
              std::pow(1.5 * 9.81, 1.5) / std::sqrt(2 * kAirDensity * 4 * disk_area(R)), 1e-10);
  EXPECT_NEAR(figure_of_merit(T, 2 * ideal_hover_power(T, R), R), 0.5, 1e-15);
  EXPECT_NEAR(axial_induced_velocity(T, 0.0, R), hover_induced_velocity(T, R), 1e-15);
}

TEST(Propeller, ClimbInducedVelocitySatisfiesMomentumBalanceAndDecreases) {
  const double T = 5.0, R = 0.15, rho = 1.2;
  const double A = kPi * R * R;
  double prev = 1e9;
  for (double Vc : {0.0, 1.0, 3.0, 10.0, 30.0}) {
    const double vi = axial_induced_velocity(T, Vc, R, rho);
    EXPECT_NEAR(2 * rho * A * (Vc + vi) * vi, T, 1e-12 * T) << Vc;
    EXPECT_LT(vi, prev);
    prev = vi;
  }
}

TEST(Propeller, NonPhysicalInputThrowsDomainError) {
  EXPECT_THROW(rotor_thrust(0.01, 100, 0.0), DomainError);
  EXPECT_THROW(rotor_thrust(0.01, 100, -0.1), DomainError);
  EXPECT_THROW(rotor_torque(0.01, 100, 0.1, 0.0), DomainError);
  EXPECT_THROW(hub_force(0.01, 100, 0.1, -1.0), DomainError);
  EXPECT_THROW(hover_induced_velocity(-1.0, 0.1), DomainError);
  EXPECT_THROW(ideal_hover_power(-1.0, 0.1), DomainError);
  EXPECT_THROW(figure_of_merit(1.0, 0.0, 0.1), DomainError);
  EXPECT_THROW(axial_induced_velocity(1.0, -1.0, 0.1), DomainError);
  EXPECT_THROW(advance_ratio(1.0, 0.0, 0.1), DomainError);
  EXPECT_THROW(thrust_coefficient(1.0, 0.0, 0.1), DomainError);
  EXPECT_THROW(ideal_vehicle_hover_power(1.0, 0, 0.1), DomainError);
}

}  // namespace
}  // namespace rodyn
