// MuJoCo 2.2.2 as an independent oracle for rodyn's kinematics and dynamics, fixed and floating
// base. MuJoCo compiles the same URDF; rodyn's exact body inertias are written into it (see
// mujoco_harness.hpp for every adjustment) and coordinates are mapped by joint name.

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mujoco_harness.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

#if __has_include("rodyn/dynamics/rnea.hpp") &&                                          \
                  __has_include("rodyn/dynamics/crba.hpp") &&                            \
                                __has_include("rodyn/dynamics/nonlinear_effects.hpp") && \
                                              __has_include("rodyn/dynamics/aba.hpp")
#define RODYN_PEERS_HAVE_DYNAMICS 1
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#endif

namespace rodyn {
namespace {

using test::rel_err;

constexpr int kSamples = 20;

struct Case {
  std::string stem;
  RootJoint root;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {{"panda", RootJoint::Fixed},
                                      {"ur5_robot", RootJoint::Fixed},
                                      {"solo12", RootJoint::FreeFlyer},
                                      {"anymal", RootJoint::FreeFlyer},
                                      {"talos_reduced", RootJoint::FreeFlyer}};
  return c;
}

struct Peer {
  std::string name;
  Model model;
  peers::MjPeer mj;
};

std::vector<Peer>& peers_list() {
  static std::vector<Peer> list = [] {
    std::vector<Peer> out;
    for (const Case& c : cases()) {
      Model m = load_urdf(test::shared_model_path(c.stem), c.root);
      peers::MjPeer p = peers::make_mujoco(m, test::shared_model_path(c.stem));
      out.push_back({c.stem, std::move(m), std::move(p)});
    }
    return out;
  }();
  return list;
}

// Keeps the worst error per quantity ("panda", "solo12_mass_matrix") and records each as the
// test property <quantity>_worst_rel_err.
struct Worst {
  std::vector<std::pair<std::string, double>> rows;
  void add(const std::string& what, double e) {
    for (auto& r : rows)
      if (r.first == what) {
        r.second = std::max(r.second, e);
        return;
      }
    rows.push_back({what, e});
  }
  void report() const {
    for (const auto& r : rows) test::record(r.first + "_worst_rel_err", r.second);
  }
};

TEST(MujocoOracle, BodiesAndJointsMapOneToOneByName) {
  for (Peer& p : peers_list()) {
    EXPECT_EQ(p.mj.m->nq, p.model.nq) << p.name;
    EXPECT_EQ(p.mj.m->nv, p.model.nv) << p.name;
    EXPECT_EQ(p.mj.m->nbody, p.model.nbodies) << p.name;
    if (p.model.floating_base) {
      EXPECT_EQ(p.mj.m->jnt_type[0], mjJNT_FREE) << p.name;
    }
  }
}

TEST(MujocoOracle, BodyPlacementsMatchMjKinematicsToRoundoff) {
  std::mt19937_64 rng(21);
  Worst worst;
  for (Peer& p : peers_list()) {
    const Model& m = p.model;
    Data d(m);
    for (int s = 0; s < kSamples; ++s) {
      const test::State x = test::random_state(m, rng);
      forward_kinematics(m, d, x.q);
      peers::set_state(m, p.mj, x.q, x.u);
      mj_kinematics(p.mj.m, p.mj.d);
      for (int i = 1; i < m.nbodies; ++i) {
        const Transform Tm = peers::body_pose(p.mj, p.mj.body_of[i]);
        const double e = std::max(rel_err(d.T_IB[i].C, Tm.C), rel_err(d.T_IB[i].r, Tm.r));
        worst.add(p.name, e);
        EXPECT_LT(e, 1e-12) << p.name << " body " << m.body_name[i];
      }
    }
  }
  worst.report();
}

TEST(MujocoOracle, PointJacobiansMatchMjJacInWorldAxes) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> off(-0.2, 0.2);
  Worst worst;
  for (Peer& p : peers_list()) {
    const Model& m = p.model;
    Data d(m);
    Matrix6X J(6, m.nv);
    std::vector<mjtNum> jacp(3 * m.nv), jacr(3 * m.nv);
    for (int s = 0; s < kSamples / 2; ++s) {
      const test::State x = test::random_state(m, rng);
      compute_joint_jacobians(m, d, x.q);
      peers::set_state(m, p.mj, x.q, x.u);
      mj_kinematics(p.mj.m, p.mj.d);
      mj_comPos(p.mj.m, p.mj.d);
      for (int i = 1; i < m.nbodies; ++i) {
        const Vector3 B_r_BP(off(rng), off(rng), off(rng));
        point_jacobian(m, d, i, B_r_BP, ReferenceFrame::World, J);
        const Vector3 I_r_IP = d.T_IB[i].act(B_r_BP);
        mj_jac(p.mj.m, p.mj.d, jacp.data(), jacr.data(), I_r_IP.data(), p.mj.body_of[i]);
        const double ep = rel_err(J.topRows<3>(), peers::from_jac(p.mj, jacp.data()));
        const double er = rel_err(J.bottomRows<3>(), peers::from_jac(p.mj, jacr.data()));
        worst.add(p.name, std::max(ep, er));
        EXPECT_LT(ep, 1e-12) << p.name << " body " << m.body_name[i];
        EXPECT_LT(er, 1e-12) << p.name << " body " << m.body_name[i];
      }
    }
  }
  worst.report();
}

#ifdef RODYN_PEERS_HAVE_DYNAMICS

constexpr double kDynTol = 1e-11;

TEST(MujocoOracle, DynamicsMatchMjForwardAndMjRne) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unif(-10.0, 10.0);
  Worst worst;
  for (Peer& p : peers_list()) {
    const Model& m = p.model;
    Data d(m);
    mjModel* mm = p.mj.m;
    mjData* md = p.mj.d;
    std::vector<mjtNum> res(m.nv);
    for (int s = 0; s < kSamples; ++s) {
      const test::State x = test::random_state(m, rng);
      Eigen::VectorXd tau(m.nv);
      for (int k = 0; k < m.nv; ++k) tau[k] = unif(rng);
      peers::set_state(m, p.mj, x.q, x.u);
      peers::to_dofs(p.mj, tau, md->qfrc_applied);
      mj_forward(mm, md);  // kinematics, M (mj_crb), qfrc_bias (mj_rne, flg_acc = 0), qacc

      const Eigen::VectorXd nle = nonlinear_effects(m, d, x.q, x.u);
      const double e_b = rel_err(nle, peers::from_dofs(p.mj, md->qfrc_bias));
      const Eigen::MatrixXd M = crba(m, d, x.q);
      const double e_M = rel_err(M, peers::full_mass_matrix(p.mj));
      const Eigen::VectorXd du = aba(m, d, x.q, x.u, tau);
      const double e_fd = rel_err(du, peers::from_dofs(p.mj, md->qacc));
      // inverse dynamics: mj_rne with flg_acc = 1 gives M u̇ + b + g
      peers::to_dofs(p.mj, x.du, md->qacc);
      mj_rne(mm, md, 1, res.data());
      const Eigen::VectorXd tau_r = rnea(m, d, x.q, x.u, x.du);
      const double e_id = rel_err(tau_r, peers::from_dofs(p.mj, res.data()));

      worst.add(p.name + "_nonlinear_effects", e_b);
      worst.add(p.name + "_mass_matrix", e_M);
      worst.add(p.name + "_forward_dynamics", e_fd);
      worst.add(p.name + "_inverse_dynamics", e_id);
      EXPECT_LT(e_b, kDynTol) << p.name;
      EXPECT_LT(e_M, kDynTol) << p.name;
      EXPECT_LT(e_fd, kDynTol) << p.name;
      EXPECT_LT(e_id, kDynTol) << p.name;
    }
  }
  worst.report();
}

#endif  // RODYN_PEERS_HAVE_DYNAMICS

}  // namespace
}  // namespace rodyn
