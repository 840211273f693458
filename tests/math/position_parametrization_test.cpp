// Tests of rodyn/math/position_parametrization.hpp.
#include "rodyn/math/angle.hpp"
#include "rodyn/math/position_parametrization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/math/quaternion.hpp"
#include "support/math_helpers.hpp"

namespace {

using rodyn::Matrix3;
using rodyn::Vector3;


using namespace rodyn::test::math;  // rng, uniform, random_*, is_close

}  // namespace

using namespace rodyn;

namespace {

constexpr PositionParametrization kAll[3] = {PositionParametrization::Cartesian,
                                             PositionParametrization::Cylindrical,
                                             PositionParametrization::Spherical};

// Parameters in the documented ranges, away from the axis.
Vector3 random_chi(PositionParametrization p) {
  switch (p) {
    case PositionParametrization::Cylindrical:
      return {uniform(0.1, 3), uniform(-kPi, kPi), uniform(-3, 3)};
    case PositionParametrization::Spherical:
      return {uniform(0.1, 3), uniform(0.05, kPi - 0.05), uniform(-kPi, kPi)};
    case PositionParametrization::Cartesian: break;
  }
  return random_vector(-3, 3);
}

}  // namespace

TEST(PositionParametrization, RoundTripsForThousandRandomPoints) {
  for (PositionParametrization p : kAll) {
    SCOPED_TRACE(to_string(p));
    for (int k = 0; k < 1000; ++k) {
      const Vector3 r = random_vector(-3, 3);
      EXPECT_TRUE(is_close(position_from_parameters(p, parametrize(p, r)), r, 0, 2e-15));
      const Vector3 chi = random_chi(p);
      EXPECT_TRUE(is_close(parametrize(p, position_from_parameters(p, chi)), chi, 0, 1e-14));
    }
  }
}

TEST(PositionParametrization, SphericalUsesPhysicsConventionPolarFromZAzimuthFromX) {
  EXPECT_TRUE(is_close(position_from_spherical(Vector3(2, 0, 0.7)), Vector3(0, 0, 2), 0, 0));
  EXPECT_TRUE(is_close(position_from_spherical(Vector3(2, kPi / 2, 0)), Vector3(2, 0, 0), 0,
                       1e-15));
  EXPECT_TRUE(is_close(position_from_spherical(Vector3(2, kPi / 2, kPi / 2)), Vector3(0, 2, 0), 0,
                       1e-15));
  EXPECT_TRUE(is_close(spherical_from_position(Vector3(0, 0, -1)), Vector3(1, kPi, 0), 0, 0));
  EXPECT_TRUE(is_close(cylindrical_from_position(Vector3(0, -2, 1)), Vector3(2, -kPi / 2, 1), 0,
                       0));
  // on the axis and at the origin the undetermined angles are 0
  EXPECT_TRUE(is_close(spherical_from_position(Vector3::Zero()), Vector3::Zero(), 0, 0));
  EXPECT_TRUE(is_close(cylindrical_from_position(Vector3(0, 0, 5)), Vector3(0, 0, 5), 0, 0));
}

TEST(PositionParametrization, EPMatchesFiniteDifferencesAndInverseRecoversRates) {
  const double h = 1e-6;
  for (PositionParametrization p : kAll) {
    SCOPED_TRACE(to_string(p));
    for (int k = 0; k < 500; ++k) {
      const Vector3 chi = random_chi(p), dchi = random_vector(-2, 2);
      const Vector3 dr_fd = (position_from_parameters(p, chi + h * dchi) -
                             position_from_parameters(p, chi - h * dchi)) /
                            (2 * h);
      const Vector3 dr = E_P(p, chi) * dchi;
      ASSERT_TRUE(is_close(dr, dr_fd, 1e-8, 1e-9));
      EXPECT_TRUE(is_close(E_P_inverse(p, chi) * dr, dchi, 1e-11, 1e-12));
      EXPECT_TRUE(is_close(E_P_inverse(p, chi) * E_P(p, chi), Matrix3::Identity(), 0, 1e-13));
    }
  }
}

TEST(PositionParametrization, NamedFunctionsEqualTheUniformInterface) {
  const Vector3 c = random_chi(PositionParametrization::Cylindrical);
  const Vector3 s = random_chi(PositionParametrization::Spherical);
  EXPECT_TRUE(is_close(E_P_cylindrical(c), E_P(PositionParametrization::Cylindrical, c), 0, 0));
  EXPECT_TRUE(is_close(E_P_spherical_inverse(s), E_P_inverse(PositionParametrization::Spherical, s),
                       0, 0));
  EXPECT_TRUE(is_close(E_P(PositionParametrization::Cartesian, s), Matrix3::Identity(), 0, 0));
  EXPECT_TRUE(is_close(E_P_inverse(PositionParametrization::Cartesian, s), Matrix3::Identity(), 0,
                       0));
  EXPECT_EQ(parametrization_size(PositionParametrization::Spherical), 3);
}

TEST(PositionParametrization, InverseThrowsDomainErrorOnTheAxisAndAtTheOrigin) {
  EXPECT_THROW(E_P_cylindrical_inverse(Vector3(0, 0.3, 1)), DomainError);
  EXPECT_THROW(E_P_spherical_inverse(Vector3(0, 0.3, 1)), DomainError);
  EXPECT_THROW(E_P_spherical_inverse(Vector3(1, 0, 1)), DomainError);
  EXPECT_THROW(E_P_spherical_inverse(Vector3(1, kPi, 1)), DomainError);
  EXPECT_THROW(E_P_inverse(PositionParametrization::Cylindrical, Vector3(0, 1, 1)), DomainError);
  try {
    E_P_spherical_inverse(Vector3(2.5, 0.0, 1));
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("theta = 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(position_from_spherical(Vector3(1, std::nan(""), 0)), DomainError);
  EXPECT_THROW(cylindrical_from_position(Vector3(1, 0, std::numeric_limits<double>::infinity())),
               DomainError);
}

// Notes error: the notes' spherical block writes r = (r cos θ sin φ, r sin θ cos φ, z), which
// is not a parametrization of position (its norm is not r); with φ polar and θ azimuth the
// correct y component is r sin θ sin φ, and the notes' E_P/E_P⁻¹ array is garbled.
TEST(SphericalCoordinates, NotesBlockIsNotAParametrizationOfPosition) {
  const double r = 1.0, th = kPi / 4, ph = kPi / 3;
  const Vector3 notes(r * std::cos(th) * std::sin(ph), r * std::sin(th) * std::cos(ph),
                      r * std::cos(ph));
  EXPECT_GT(std::abs(notes.norm() - r), 0.1);
  // ours, with θ polar and φ azimuth, has norm r for every angle
  for (int k = 0; k < 100; ++k) {
    const Vector3 chi = random_chi(PositionParametrization::Spherical);
    EXPECT_NEAR(position_from_spherical(chi).norm(), chi[0], 1e-14);
  }
  // the notes' first E_P row [cθsφ, −r sθsφ, r cθcφ] differs from ∂x/∂(r, θ, φ) of ours
  // in the same (r, azimuth θ, polar φ) naming: x = r cθ sφ → [cθsφ, −r sθsφ, r cθcφ] (this row
  // is right), but the second row [sθsφ, r cθsφ, r cθsφ] has r cθsφ where ∂y/∂φ = r sθcφ.
  const Vector3 chi(r, ph, th);  // ours: polar = ph, azimuth = th
  const Matrix3 E = E_P_spherical(chi);
  EXPECT_NEAR(E(1, 1), r * std::cos(ph) * std::sin(th), 1e-15);         // ∂y/∂polar = r cφ sθ
  EXPECT_GT(std::abs(E(1, 1) - r * std::cos(th) * std::sin(ph)), 0.1);  // the notes' entry
}

TEST(PositionParametrization, NamesRoundTripAndUnknownNamesThrowNameError) {
  for (PositionParametrization p : kAll)
    EXPECT_EQ(position_parametrization_from_string(to_string(p)), p);
  EXPECT_THROW(position_parametrization_from_string("polar"), NameError);
}
