// Multi-task control with equal and strict priorities (wbc/prioritized_control.hpp) on ANYmal
// standing on its four feet: the strict hierarchy against a null-space-basis solve of the
// lexicographic problem (a second algorithm), the stacked solve against the normal equations.
#include "rodyn/wbc/prioritized_control.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rodyn/contact/contact_jacobian.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

using test::rel_err;

// ANYmal at a random standing-like state, its four feet as contacts; the tasks: contact,
// base pose (6), CoM (3), posture (12), each with a random target.
struct Scene {
  const Model& m = test::shared_model("anymal");
  Data d{m};
  ContactSet contacts{m, {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"}, ContactType::Point};
  ContactData cdata{m, contacts};
  Eigen::VectorXd q, u;
  MotionTask contact{"contact", 12, 18}, base{"base", 6, 18}, com{"com", 3, 18},
      posture{"posture", 12, 18};

  explicit Scene(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    q = neutral(m);
    const double posture0[12] = {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8};
    for (int k = 0; k < 12; ++k) q[7 + k] = posture0[k] + 0.1 * uni(rng);
    u = 0.2 * Eigen::VectorXd::NullaryExpr(m.nv, [&] { return uni(rng); });
    compute_contact_kinematics(m, d, contacts, cdata, q, u);
    contact_task(cdata, contact);
    const int base_frame = m.frame_id("base");
    Transform T = frame_placement(m, d, base_frame);
    T.r += Vector3(0.02, -0.01, 0.03);
    frame_task(m, d, base_frame, T, Vector6::Zero(), Vector6::Zero(),
               MotionTaskGains::uniform(6, 10.0), base);
    Eigen::VectorXd q_des = q;
    for (int k = 0; k < 12; ++k) q_des[7 + k] += 0.05 * uni(rng);
    posture_task(m, q, u, q_des, MotionTaskGains::uniform(12, 5.0), posture);
    com_task(m, d, q, u, Vector3(0.0, 0.0, 0.5), Vector3::Zero(), Vector3::Zero(),
             MotionTaskGains::uniform(3, 5.0), com);
  }
};

// The lexicographic optimum by a second algorithm: x = x₁ + Z₁ y with Z₁ an orthonormal null
// basis of J₁ (from a full SVD), y the least squares of the next task in it, and so on.
Eigen::VectorXd lexicographic(const std::vector<MotionTask>& tasks) {
  const Eigen::Index nv = tasks[0].J.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nv);
  Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(nv, nv);
  for (const MotionTask& t : tasks) {
    if (Z.cols() == 0) break;
    const Eigen::MatrixXd A = t.J * Z;
    const Eigen::VectorXd b = t.dw - t.dJ_u - t.J * x;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::VectorXd& s = svd.singularValues();
    int r = 0;
    while (r < s.size() && s[r] > 1e-9 * std::max(1.0, s[0])) ++r;
    const Eigen::MatrixXd V = svd.matrixV();
    x += Z * (V.leftCols(r) * (svd.matrixU().leftCols(r).transpose() * b).cwiseQuotient(s.head(r)));
    Z = Eigen::MatrixXd(Z * V.rightCols(V.cols() - r));
  }
  return x;
}

TEST(PrioritizedControl, StrictPriorityIsTheLexicographicOptimum) {
  double worst = 0, contact_residual = 0, base_residual = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Scene s(seed);
    for (const std::vector<MotionTask>& tasks :
         {std::vector<MotionTask>{s.contact, s.com, s.posture},
          std::vector<MotionTask>{s.contact, s.base, s.posture},
          std::vector<MotionTask>{s.com, s.contact, s.posture}}) {
      PrioritizedControlData pd;
      const Eigen::VectorXd du = prioritized_task_accelerations(tasks, pd);
      worst = std::max(worst, rel_err(du, lexicographic(tasks)));
      ASSERT_EQ(pd.residual.size(), tasks.size());
    }
    PrioritizedControlData pd;
    prioritized_task_accelerations({s.contact, s.base, s.posture}, pd);
    contact_residual = std::max(contact_residual, pd.residual[0]);
    base_residual = std::max(base_residual, pd.residual[1]);
    EXPECT_EQ(pd.rank[0], 12);  // four feet fix 12 directions
    EXPECT_EQ(pd.rank[1], 6);   // the base the remaining 6 ...
    EXPECT_EQ(pd.rank[2], 0);   // ... and nothing is left for the posture (nv = 18)
  }
  test::record("prioritized_vs_lexicographic_rel_err", worst);
  test::record("prioritized_contact_residual", contact_residual);
  test::record("prioritized_base_residual", base_residual);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(contact_residual, 1e-9);  // both feasible: held exactly
  EXPECT_LT(base_residual, 1e-9);
}

TEST(PrioritizedControl, EqualPriorityIsTheWeightedLeastSquares) {
  Scene s(7);
  std::vector<MotionTask> tasks = {s.contact, s.com, s.posture};
  tasks[0].weight.setConstant(100.0);
  tasks[2].weight.setConstant(0.1);
  PrioritizedControlData pd;
  const Eigen::VectorXd du = stacked_task_accelerations(tasks, pd);
  // normal equations (full column rank: 12 + 3 + 12 rows, rank 18) Σ Jᵀ W J u̇ = Σ Jᵀ W r
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(18, 18);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(18);
  for (const MotionTask& t : tasks) {
    H += t.J.transpose() * t.weight.asDiagonal() * t.J;
    g += t.J.transpose() * t.weight.asDiagonal() * (t.dw - t.dJ_u);
  }
  const double e = rel_err(du, H.ldlt().solve(g));
  test::record("stacked_vs_normal_equations_rel_err", e);
  EXPECT_LT(e, 1e-9);
  EXPECT_THROW(stacked_task_accelerations({}, pd), SizeError);
}

}  // namespace
}  // namespace rodyn
