#include "rodyn/dynamics/regressor.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include <Eigen/SVD>
#include <cmath>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/identification.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/pinocchio_refs.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::sci;

using test::rel_err;

TEST(JointTorqueRegressor, TimesParametersEqualsRnea) {
  std::mt19937_64 rng(41);
  double worst = 0.0;
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const Eigen::VectorXd theta = inertial_parameters(m);
    for (int s = 0; s < 3; ++s) {
      const test::State x = test::random_state(m, rng);
      const Eigen::MatrixXd Y = joint_torque_regressor(m, d, x.q, x.u, x.du);
      ASSERT_EQ(Y.rows(), m.nv);
      ASSERT_EQ(Y.cols(), 10 * (m.nbodies - 1));
      const Eigen::VectorXd tau = rnea(m, d, x.q, x.u, x.du);
      const double e = rel_err(Y * theta, tau);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-10) << nm.name;
    }
  }
  RecordProperty("worst_rel_err", sci(worst));
}

TEST(JointTorqueRegressor, TimesParametersEqualsPinocchioRnea) {
  for (const std::string& stem : test::reference_stems()) {
    const Model& m = test::shared_model(stem);
    Data d(m);
    const Eigen::VectorXd theta = inertial_parameters(m);
    const test::RefModel ref = test::load_reference(stem, m);
    for (const test::RefSample& s : ref.samples) {
      const Eigen::MatrixXd Y = joint_torque_regressor(m, d, s.q, s.u, s.du);
      EXPECT_LT(rel_err(Y * theta, s.tau_rnea), 1e-10) << stem;
    }
  }
}

// Each body's block depends only on that body's own parameters: scaling one body's
// parameters changes τ exactly by the block's contribution (linearity in θ).
TEST(JointTorqueRegressor, IsLinearInEachBodysParameters) {
  std::mt19937_64 rng(42);
  const Model& m0 = test::shared_model("ur5_robot");
  Model m = m0;
  Data d(m);
  const test::State x = test::random_state(m, rng);
  const Eigen::MatrixXd Y = joint_torque_regressor(m, d, x.q, x.u, x.du);
  const int i = 3;
  const Eigen::Matrix<double, 10, 1> th = m.inertia[i].parameters();
  m.inertia[i] = SpatialInertia::from_parameters(2.0 * th);
  Data d2(m);
  const Eigen::VectorXd tau2 = rnea(m, d2, x.q, x.u, x.du);
  const Eigen::VectorXd tau1 = rnea(m0, d, x.q, x.u, x.du);
  EXPECT_LT(rel_err(tau2 - tau1, Y.middleCols<10>(10 * (i - 1)) * th), 1e-10);
}

TEST(JointTorqueRegressor, DoesNotAllocateIntoAPreallocatedMatrix) {
  std::mt19937_64 rng(43);
  for (const auto& nm : test::test_models()) {
    const Model& m = nm.model;
    Data d(m);
    const test::State x = test::random_state(m, rng);
    Eigen::MatrixXd Y(m.nv, 10 * (m.nbodies - 1));
    joint_torque_regressor(m, d, x.q, x.u, x.du, Y);
    const test::NoAllocGuard guard;
    joint_torque_regressor(m, d, x.q, x.u, x.du, Y);
  }
}

TEST(JointTorqueRegressor, RejectsWrongOutputSize) {
  const Model& m = test::shared_model("panda");
  Data d(m);
  const Eigen::VectorXd q = neutral(m), z = Eigen::VectorXd::Zero(m.nv);
  Eigen::MatrixXd Y(m.nv, 3);
  EXPECT_THROW(joint_torque_regressor(m, d, q, z, z, Y), SizeError);
  EXPECT_THROW(joint_torque_regressor(m, d, q, Eigen::VectorXd::Zero(2), z), SizeError);
}

// ---- identification (identification.hpp) --------------------------------------------

struct Samples {
  std::vector<Eigen::MatrixXd> Y;
  std::vector<Eigen::VectorXd> tau;  // noise-free rnea torques
};

Samples simulate(const Model& m, int n, std::mt19937_64& rng) {
  Data d(m);
  Samples s;
  for (int k = 0; k < n; ++k) {
    test::State x = test::random_state(m, rng);
    x.u *= 2.0;
    x.du *= 5.0;
    s.Y.push_back(joint_torque_regressor(m, d, x.q, x.u, x.du));
    s.tau.push_back(rnea(m, d, x.q, x.u, x.du));
  }
  return s;
}

class Identification : public ::testing::TestWithParam<const char*> {};

// Noise-free data: the base parameters are recovered (θ_B = K θ_true) and predict held-out
// torques to round-off; the rank is the numerical rank of the stacked regressor (SVD).
TEST_P(Identification, RecoversBaseParametersFromNoiseFreeData) {
  const Model& m = test::shared_model(GetParam());
  std::mt19937_64 rng(81);
  const Samples train = simulate(m, 60, rng), test_set = simulate(m, 20, rng);
  const IdentificationResult r = identify_base_parameters(train.Y, train.tau);
  const Eigen::VectorXd theta = inertial_parameters(m);
  ASSERT_EQ(r.num_parameters, 10 * (m.nbodies - 1));
  // rank against the SVD of W (independent decision with a clear gap)
  Eigen::MatrixXd W(60 * m.nv, r.num_parameters);
  for (int k = 0; k < 60; ++k) W.middleRows(k * m.nv, m.nv) = train.Y[k];
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(W).singularValues();
  int svd_rank = 0;
  while (svd_rank < sv.size() && sv[svd_rank] > 1e-9 * sv[0]) ++svd_rank;
  EXPECT_EQ(r.rank, svd_rank);
  if (r.rank < sv.size()) {
    EXPECT_LT(sv[r.rank], 1e-12 * sv[0]);
  }
  EXPECT_LT(rel_err(r.theta_base, r.base_map * theta), 1e-8);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k)
    worst = std::max(worst, rel_err(r.predict(test_set.Y[k]), test_set.tau[k]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(r.residual_rms, 1e-9);
  EXPECT_GT(r.condition_number, 1.0);
  RecordProperty("rank", r.rank);
  RecordProperty("heldout_rel_err", sci(worst));
  RecordProperty("condition_number", sci(r.condition_number));
}

// Gaussian torque noise σ: the held-out prediction error is of the order of σ and the
// residual rms estimates σ.
TEST_P(Identification, SmallNoiseGivesSmallError) {
  const Model& m = test::shared_model(GetParam());
  std::mt19937_64 rng(82);
  Samples train = simulate(m, 200, rng);
  const Samples test_set = simulate(m, 20, rng);
  const double sigma = 1e-3;
  std::normal_distribution<double> noise(0.0, sigma);
  for (Eigen::VectorXd& t : train.tau)
    for (Eigen::Index i = 0; i < t.size(); ++i) t[i] += noise(rng);
  const IdentificationResult r = identify_base_parameters(train.Y, train.tau);
  double rms = 0.0;
  int n = 0;
  for (int k = 0; k < 20; ++k) {
    rms += (r.predict(test_set.Y[k]) - test_set.tau[k]).squaredNorm();
    n += m.nv;
  }
  rms = std::sqrt(rms / n);
  EXPECT_LT(rms, 3 * sigma);
  EXPECT_NEAR(r.residual_rms, sigma, 0.2 * sigma);
  RecordProperty("heldout_rms", sci(rms));
}

INSTANTIATE_TEST_SUITE_P(Arms, Identification, ::testing::Values("panda", "ur5_robot"));

TEST(IdentifyBaseParameters, BaseMapMergesDuplicatedColumns) {
  // columns 0 and 2 equal, column 3 = 2·column 1: rank 2, θ_B combinations as expected
  Eigen::MatrixXd W(5, 4);
  W << 1, 2, 1, 4,   //
      0, 1, 0, 2,    //
      3, -1, 3, -2,  //
      2, 0.5, 2, 1,  //
      -1, 4, -1, 8;
  const Eigen::Vector4d theta(0.5, 1.5, 2.0, -0.25);
  const IdentificationResult r = identify_base_parameters(W, W * theta);
  EXPECT_EQ(r.rank, 2);
  EXPECT_LT(rel_err(r.theta_base, r.base_map * theta), 1e-12);
  EXPECT_LT(rel_err(r.base_map * Eigen::Vector4d(1, 0, -1, 0), Eigen::Vector2d::Zero()), 1e-12);
  EXPECT_LT(r.residual_norm, 1e-12);
}

TEST(IdentifyBaseParameters, RejectsBadInput) {
  EXPECT_THROW(identify_base_parameters(Eigen::MatrixXd::Zero(3, 2), Eigen::VectorXd::Zero(3)),
               DomainError);
  EXPECT_THROW(identify_base_parameters(Eigen::MatrixXd::Ones(3, 2), Eigen::VectorXd::Zero(2)),
               SizeError);
  EXPECT_THROW(identify_base_parameters(std::vector<Eigen::MatrixXd>{},
                                        std::vector<Eigen::VectorXd>{}),
               SizeError);
  Eigen::MatrixXd W = Eigen::MatrixXd::Ones(3, 2);
  W(1, 1) = std::nan("");
  EXPECT_THROW(identify_base_parameters(W, Eigen::VectorXd::Zero(3)), DomainError);
}

}  // namespace
}  // namespace rodyn
