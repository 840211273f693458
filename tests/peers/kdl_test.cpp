// Orocos KDL 1.5.1 as an independent oracle for rodyn's kinematics and (fixed-base) dynamics.
// The KDL tree is built by kdl_parser from the same URDF text; joints are mapped by name.
//
// Fingers: panda's finger joints are movable in rodyn but not on the chain panda_link0 →
// panda_hand_tcp. Kinematics of chain frames do not depend on them. For the chain dynamics we
// compare against a rodyn model loaded from the URDF with the two finger links removed (the
// chain then contains every remaining link); the full panda (fingers included) is compared
// with KDL's TreeIdSolver_RNE, which sees the whole tree.

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "kdl_harness.hpp"
#include "peer_urdf.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

#if __has_include("rodyn/dynamics/rnea.hpp") &&               \
                  __has_include("rodyn/dynamics/crba.hpp") && \
                                __has_include("rodyn/dynamics/nonlinear_effects.hpp")
#define RODYN_PEERS_HAVE_DYNAMICS 1
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#endif

namespace rodyn {
namespace {

using test::rel_err;

constexpr int kSamples = 60;

struct ChainCase {
  std::string stem, root, tip;
};

const std::vector<ChainCase>& chain_cases() {
  static const std::vector<ChainCase> cases = {
      {"panda", "panda_link0", "panda_link8"},    {"panda", "panda_link0", "panda_hand"},
      {"panda", "panda_link0", "panda_hand_tcp"}, {"ur5_robot", "world", "tool0"},
      {"ur5_robot", "world", "ee_link"},
  };
  return cases;
}

Model load_fixed(const std::string& stem) {
  return load_urdf(test::shared_model_path(stem), RootJoint::Fixed);
}

TEST(KdlOracle, ChainJointsMapOntoRodynJointsByName) {
  for (const ChainCase& c : chain_cases()) {
    const Model m = load_fixed(c.stem);
    const peers::KdlModel k =
        peers::make_kdl(m, peers::read_text(test::shared_model_path(c.stem)), c.root, c.tip);
    EXPECT_EQ(k.chain.getNrOfJoints(), c.stem == "panda" ? 7u : 6u) << c.stem;
    EXPECT_EQ(static_cast<int>(k.tree.getNrOfJoints()), m.nv) << c.stem;
    for (int v : k.tree_v) EXPECT_GE(v, 0);
  }
}

TEST(KdlOracle, TipPoseMatchesChainFkSolverPosToRoundoff) {
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (const ChainCase& c : chain_cases()) {
    const Model m = load_fixed(c.stem);
    Data d(m);
    const peers::KdlModel k =
        peers::make_kdl(m, peers::read_text(test::shared_model_path(c.stem)), c.root, c.tip);
    KDL::ChainFkSolverPos_recursive fk(k.chain);
    const int f = m.frame_id(c.tip);
    KDL::JntArray q;
    for (int s = 0; s < kSamples; ++s) {
      const test::State x = test::random_state(m, rng);
      forward_kinematics(m, d, x.q);
      const Transform T = frame_placement(m, d, f);
      peers::to_kdl(x.q, k.chain_v, q);  // 1-dof joints: idx_q == idx_v on these arms
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(q, F), 0);
      const Transform Tk = peers::to_transform(F);
      const double e = std::max(rel_err(T.C, Tk.C), rel_err(T.r, Tk.r));
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-12) << c.stem << " " << c.tip;
    }
  }
  test::record("worst_rel_err", worst);
}

TEST(KdlOracle, TipJacobianMatchesChainJntToJacSolverInWorldAxesAtTheTip) {
  std::mt19937_64 rng(12);
  double worst = 0.0;
  for (const ChainCase& c : chain_cases()) {
    const Model m = load_fixed(c.stem);
    Data d(m);
    const peers::KdlModel k =
        peers::make_kdl(m, peers::read_text(test::shared_model_path(c.stem)), c.root, c.tip);
    KDL::ChainJntToJacSolver jac(k.chain);
    const int f = m.frame_id(c.tip);
    KDL::JntArray q;
    KDL::Jacobian Jk(k.chain.getNrOfJoints());
    Matrix6X J(6, m.nv);
    for (int s = 0; s < kSamples; ++s) {
      const test::State x = test::random_state(m, rng);
      compute_joint_jacobians(m, d, x.q);
      frame_jacobian(m, d, f, ReferenceFrame::World, J);
      peers::to_kdl(x.q, k.chain_v, q);
      ASSERT_GE(jac.JntToJac(q, Jk), 0);
      // KDL: base (= world) axes, reference point at the end-effector, rows [v; ω]
      const Eigen::MatrixXd Jr = peers::to_rodyn_columns(Jk, k.chain_v, m.nv);
      const double e = rel_err(J, Jr);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-12) << c.stem << " " << c.tip;
    }
  }
  test::record("worst_rel_err", worst);
}

#ifdef RODYN_PEERS_HAVE_DYNAMICS

constexpr double kDynTol = 1e-12;

// A fixed-base model whose every moving link lies on the KDL chain root → tip.
struct DynCase {
  std::string name, xml, root, tip;
};

std::vector<DynCase> dyn_cases() {
  const std::string panda = peers::read_text(test::shared_model_path("panda"));
  return {
      {"panda (no fingers)", peers::remove_links(panda, {"panda_leftfinger", "panda_rightfinger"}),
       "panda_link0", "panda_hand_tcp"},
      {"ur5_robot", peers::read_text(test::shared_model_path("ur5_robot")), "world", "tool0"},
  };
}

TEST(KdlOracle, ChainIdSolverRneMatchesRneaWithGravity) {
  std::mt19937_64 rng(13);
  double worst = 0.0;
  for (const DynCase& c : dyn_cases()) {
    const Model m = load_urdf_string(c.xml, RootJoint::Fixed, c.name);
    Data d(m);
    const peers::KdlModel k = peers::make_kdl(m, c.xml, c.root, c.tip);
    ASSERT_EQ(static_cast<int>(k.chain.getNrOfJoints()), m.nv) << c.name;
    KDL::ChainIdSolver_RNE id(k.chain, k.gravity);
    KDL::JntArray q, qd, qdd, tau(k.chain.getNrOfJoints());
    KDL::Wrenches f_ext(k.chain.getNrOfSegments(), KDL::Wrench::Zero());
    Eigen::VectorXd tau_k(m.nv);
    for (int s = 0; s < kSamples; ++s) {
      const test::State x = test::random_state(m, rng);
      rnea(m, d, x.q, x.u, x.du);
      peers::to_kdl(x.q, k.chain_v, q);
      peers::to_kdl(x.u, k.chain_v, qd);
      peers::to_kdl(x.du, k.chain_v, qdd);
      ASSERT_GE(id.CartToJnt(q, qd, qdd, f_ext, tau), 0);
      peers::from_kdl(tau, k.chain_v, tau_k);
      const double e = rel_err(d.tau, tau_k);
      worst = std::max(worst, e);
      EXPECT_LT(e, kDynTol) << c.name;
    }
  }
  test::record("worst_rel_err", worst);
}

TEST(KdlOracle, ChainDynParamMatchesCrbaCoriolisAndGravity) {
  std::mt19937_64 rng(14);
  double worst_M = 0.0, worst_b = 0.0, worst_g = 0.0;
  for (const DynCase& c : dyn_cases()) {
    const Model m = load_urdf_string(c.xml, RootJoint::Fixed, c.name);
    Data d(m);
    const peers::KdlModel k = peers::make_kdl(m, c.xml, c.root, c.tip);
    KDL::ChainDynParam dyn(k.chain, k.gravity);
    const unsigned n = k.chain.getNrOfJoints();
    KDL::JntArray q, qd, cor(n), grav(n);
    KDL::JntSpaceInertiaMatrix H(n);
    Eigen::VectorXd b_k(m.nv), g_k(m.nv);
    for (int s = 0; s < kSamples; ++s) {
      const test::State x = test::random_state(m, rng);
      peers::to_kdl(x.q, k.chain_v, q);
      peers::to_kdl(x.u, k.chain_v, qd);
      ASSERT_GE(dyn.JntToMass(q, H), 0);
      ASSERT_GE(dyn.JntToCoriolis(q, qd, cor), 0);
      ASSERT_GE(dyn.JntToGravity(q, grav), 0);
      peers::from_kdl(cor, k.chain_v, b_k);
      peers::from_kdl(grav, k.chain_v, g_k);
      crba(m, d, x.q);
      const Eigen::MatrixXd M = d.M;
      const Eigen::VectorXd g = generalized_gravity(m, d, x.q);
      const Eigen::VectorXd nle = nonlinear_effects(m, d, x.q, x.u);
      const double eM = rel_err(M, peers::to_rodyn_matrix(H, k.chain_v, m.nv));
      const double eb = rel_err(nle - g, b_k);
      const double eg = rel_err(g, g_k);
      worst_M = std::max(worst_M, eM);
      worst_b = std::max(worst_b, eb);
      worst_g = std::max(worst_g, eg);
      EXPECT_LT(eM, kDynTol) << c.name;
      EXPECT_LT(eb, kDynTol) << c.name;
      EXPECT_LT(eg, kDynTol) << c.name;
    }
  }
  test::record("worst_rel_err_mass_matrix", worst_M);
  test::record("worst_rel_err_coriolis", worst_b);
  test::record("worst_rel_err_gravity", worst_g);
}

TEST(KdlOracle, TreeIdSolverRneMatchesRneaOnTheWholePandaWithFingers) {
  std::mt19937_64 rng(15);
  const Model m = load_fixed("panda");
  Data d(m);
  const peers::KdlModel k = peers::make_kdl(m, peers::read_text(test::shared_model_path("panda")),
                                            "panda_link0", "panda_hand");
  KDL::TreeIdSolver_RNE id(k.tree, k.gravity);
  KDL::JntArray q, qd, qdd, tau(k.tree.getNrOfJoints());
  const KDL::WrenchMap f_ext;
  Eigen::VectorXd tau_k(m.nv);
  double worst = 0.0;
  for (int s = 0; s < kSamples; ++s) {
    const test::State x = test::random_state(m, rng);
    rnea(m, d, x.q, x.u, x.du);
    peers::to_kdl(x.q, k.tree_v, q);
    peers::to_kdl(x.u, k.tree_v, qd);
    peers::to_kdl(x.du, k.tree_v, qdd);
    ASSERT_GE(id.CartToJnt(q, qd, qdd, f_ext, tau), 0);
    peers::from_kdl(tau, k.tree_v, tau_k);
    const double e = rel_err(d.tau, tau_k);
    worst = std::max(worst, e);
    EXPECT_LT(e, kDynTol);
  }
  test::record("worst_rel_err", worst);
}

#endif  // RODYN_PEERS_HAVE_DYNAMICS

}  // namespace
}  // namespace rodyn
