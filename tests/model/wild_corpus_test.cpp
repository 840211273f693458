// Every URDF of ../shared/models/wild/ (real robot descriptions as published): the 44 that
// urdfdom parses load with their inertial values as written, fixed and free-flyer, and pass
// self-consistency checks at random states; the two broken ones fail with their error.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <filesystem>
#include <cmath>
#include <map>
#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/dynamics/minverse.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

namespace fs = std::filesystem;

std::string wild_dir() { return std::string(RODYN_SHARED_MODELS_DIR) + "/wild"; }

std::vector<std::string> wild_files() {
  std::vector<std::string> files;
  if (!fs::is_directory(wild_dir())) return files;
  for (const auto& e : fs::directory_iterator(wild_dir()))
    if (e.path().extension() == ".urdf") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// The files urdfdom itself rejects, with what the error must name.
const std::map<std::string, std::string>& broken() {
  static const std::map<std::string, std::string> table = {
      {"falcon--falcon.urdf", "child link"},
      {"ur--ur3.urdf", "name"},
  };
  return table;
}

// Self-consistency of one model at a random state (the checks of issue 11):
// rnea = M u̇ + nle, M symmetric, g = rnea(q, 0, 0), T = ½ uᵀ M u, Jacobians against finite
// differences of frame placements, aba(q, u, rnea(q, u, u̇)) = u̇ when M is positive definite
// (and a SingularInertiaError naming a joint when it is not).
void check_model(const std::string& label, const Model& m, std::mt19937_64& rng) {
  if (m.nv == 0) return;  // a single link welded to the world: nothing moves
  Data d(m);
  test::State s = test::random_state(m, rng);
  // iris writes its rotor limits as ±1e16 rad: a uniform sample there is ~1e15 rad, where a
  // finite-difference step vanishes in rounding; the same angle modulo 2π is within limits
  for (int i = 1; i < m.nbodies; ++i)
    if (m.joint_type[i] == JointType::Revolute) {
      const int iq = m.idx_q[i];
      if (m.upper_position_limit[iq] - m.lower_position_limit[iq] > 4 * M_PI)
        s.q[iq] = std::remainder(s.q[iq], 2 * M_PI);
    }
  const Eigen::VectorXd tau = rnea(m, d, s.q, s.u, s.du);
  const Eigen::MatrixXd M = crba(m, d, s.q);
  const Eigen::VectorXd nle = nonlinear_effects(m, d, s.q, s.u);
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  ASSERT_TRUE(tau.allFinite() && M.allFinite() && nle.allFinite()) << label;
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-13 * scale) << label;
  EXPECT_LT(test::rel_err(tau, M * s.du + nle), 1e-10) << label;
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nv);
  EXPECT_LT(test::rel_err(rnea(m, d, s.q, z, z), generalized_gravity(m, d, s.q)), 1e-12) << label;
  const double T = kinetic_energy(m, d, s.q, s.u);
  EXPECT_NEAR(T, 0.5 * s.u.dot(M * s.u), 1e-10 * std::max(1.0, std::abs(T))) << label;

  // Jacobians of a few frames against central differences of their placements
  compute_joint_jacobians(m, d, s.q);
  update_frame_placements(m, d);
  const int nf = static_cast<int>(m.frames.size());
  for (int f : {nf - 1, nf / 2}) {
    Matrix6X J(6, m.nv);
    frame_jacobian(m, d, f, ReferenceFrame::World, J);
    Data d2(m);
    const double h = 1e-6;
    Matrix6X J_fd(6, m.nv);
    for (int k = 0; k < m.nv; ++k) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(m.nv);
      e[k] = h;
      forward_kinematics(m, d2, integrate(m, s.q, e));
      update_frame_placements(m, d2);
      const Transform Tp = frame_placement(m, d2, f);
      forward_kinematics(m, d2, integrate(m, s.q, -e));
      update_frame_placements(m, d2);
      const Transform Tm = frame_placement(m, d2, f);
      J_fd.block<3, 1>(0, k) = (Tp.r - Tm.r) / (2 * h);
      const Matrix3 dC = (Tp.C - Tm.C) / (2 * h) * ((Tp.C + Tm.C) / 2).transpose();
      J_fd.block<3, 1>(3, k) =
          0.5 * Vector3(dC(2, 1) - dC(1, 2), dC(0, 2) - dC(2, 0), dC(1, 0) - dC(0, 1));
    }
    EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, J.cwiseAbs().maxCoeff()))
        << label << " frame " << m.frames[f].name;
  }

  // forward dynamics where M is positive definite, a typed report where it is not
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M, Eigen::EigenvaluesOnly);
  const double lmin = eig.eigenvalues().minCoeff(), lmax = eig.eigenvalues().maxCoeff();
  try {
    const Eigen::VectorXd du = aba(m, d, s.q, s.u, tau);
    ASSERT_TRUE(du.allFinite()) << label;
    EXPECT_GT(lmin, 0.0) << label << ": aba answered on an indefinite M";
    const double cond = lmax / lmin;
    EXPECT_LT((du - s.du).cwiseAbs().maxCoeff(), 1e-13 * cond * std::max(1.0, s.du.norm()))
        << label << " (cond " << cond << ")";
  } catch (const SingularInertiaError& e) {
    EXPECT_LT(lmin, 1e-12 * lmax) << label << ": " << e.what();
    EXPECT_TRUE(m.has_joint(e.joint())) << label << ": " << e.what();
    EXPECT_THROW(compute_minverse(m, d, s.q), SingularInertiaError) << label;
  }
}

TEST(WildCorpus, EveryParseableFileLoadsAndComputesFixedAndFloating) {
  const std::vector<std::string> files = wild_files();
  ASSERT_EQ(files.size(), 46u) << "the corpus of 46 published URDFs is missing from " << wild_dir();
  std::mt19937_64 rng(1111);
  int loaded = 0, refused = 0, singular = 0;
  for (const std::string& path : files) {
    const std::string name = fs::path(path).filename().string();
    const auto bad = broken().find(name);
    if (bad != broken().end()) {
      try {
        load_urdf(path);
        ADD_FAILURE() << name << ": a broken file loaded";
      } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(bad->second), std::string::npos) << e.what();
        ++refused;
      }
      continue;
    }
    for (RootJoint root : {RootJoint::Fixed, RootJoint::FreeFlyer}) {
      const std::string label = name + (root == RootJoint::Fixed ? " (fixed)" : " (free-flyer)");
      Model m;
      try {
        m = load_urdf(path, root);
      } catch (const Error& e) {
        ADD_FAILURE() << label << ": " << e.what();
        continue;
      }
      if (root == RootJoint::FreeFlyer) {
        EXPECT_TRUE(m.floating_base) << label;
        ++loaded;
      }
      for (const ModelWarning& w : m.warnings)
        EXPECT_NE(w.message.find("link '" + w.link + "'"), std::string::npos) << w.message;
      for (int k = 0; k < 2; ++k) check_model(label, m, rng);
      if (m.nv == 0) continue;
      Data d(m);
      try {
        aba(m, d, neutral(m), Eigen::VectorXd::Zero(m.nv), Eigen::VectorXd::Zero(m.nv));
      } catch (const SingularInertiaError&) {
        ++singular;
      }
    }
  }
  EXPECT_EQ(refused, 2);
  EXPECT_EQ(loaded, static_cast<int>(files.size()) - 2);
  test::record("wild_loaded", loaded);
  test::record("wild_singular_aba", singular);
}

// The inertia classes the corpus is known to contain are reported, on the links named in
// its README (the exact link lists are in the closing note of issue 11).
TEST(WildCorpus, KnownIrregularitiesAreReportedNotRefused) {
  ASSERT_EQ(wild_files().size(), 46u) << "the corpus is missing from " << wild_dir();
  auto kinds = [](const std::string& file) {
    std::map<ModelWarningKind, int> count;
    for (const ModelWarning& w : load_urdf(wild_dir() + "/" + file).warnings) ++count[w.kind];
    return count;
  };
  for (const char* f : {"alex--alex_psyonic_hands.urdf", "allegro_hand--allegro_left_hand.urdf",
                        "romeo--romeo.urdf", "tiago--tiago_dual.urdf", "tiago--tiago_no_hand.urdf"})
    EXPECT_GT(kinds(f)[ModelWarningKind::TriangleInequality], 0) << f;
  EXPECT_GT(kinds("romeo--romeo_laas_small.urdf")[ModelWarningKind::NonPositiveMoment], 0);
  // icub's l_ankle_2: a zero tensor with ixz = 1.35525e-20 and 0.2675 kg is a point mass,
  // not an asymmetric or non-physical tensor
  bool point_mass = false;
  for (const ModelWarning& w : load_urdf(wild_dir() + "/icub--icub.urdf").warnings)
    if (w.link == "l_ankle_2") {
      EXPECT_EQ(w.kind, ModelWarningKind::NonPositiveMoment) << w.message;
      point_mass = w.message.find("point mass") != std::string::npos;
    }
  EXPECT_TRUE(point_mass);
  // strict refuses what the default reports
  UrdfOptions strict;
  strict.strict = true;
  EXPECT_THROW(load_urdf(wild_dir() + "/romeo--romeo.urdf", strict), ModelError);
}

// Pinocchio's aba returns non-finite accelerations on these four at the neutral
// configuration (shared/models/wild/README.md); rodyn names the joint.
TEST(WildCorpus, SingularMassMatricesAreReportedWithTheJoint) {
  ASSERT_EQ(wild_files().size(), 46u) << "the corpus is missing from " << wild_dir();
  for (const char* f : {"bravo7--bravo7_gripper.urdf", "falcon--falcon_bravo7_gripper.urdf",
                        "romeo--romeo.urdf", "romeo--romeo_laas_small.urdf"}) {
    const Model m = load_urdf(wild_dir() + "/" + f);
    Data d(m);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nv);
    try {
      aba(m, d, neutral(m), z, z);
      ADD_FAILURE() << f << ": aba answered";
    } catch (const SingularInertiaError& e) {
      EXPECT_TRUE(m.has_joint(e.joint())) << e.what();
      EXPECT_NE(std::string(e.what()).find("'" + e.joint() + "'"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace rodyn
