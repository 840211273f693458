// Batch evaluation (batch/batch_evaluator.hpp): every batch entry point on 1, 2 and 3 workers
// gives bit for bit what the serial call gives sample by sample; errors name the sample; the
// thread pool's chunks cover every item once and its errors reach the caller.
#include "rodyn/batch/batch_evaluator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/dynamics/rnea_derivatives.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "support/no_alloc.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

struct Inputs {
  RowMatrixXd Q, U, dU, tau;
};

Inputs inputs(const Model& m, int N, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Inputs in;
  in.Q.resize(N, m.nq);
  in.U.resize(N, m.nv);
  in.dU.resize(N, m.nv);
  in.tau.resize(N, m.nv);
  for (int i = 0; i < N; ++i) {
    const test::State x = test::random_state(m, rng);
    in.Q.row(i) = x.q.transpose();
    in.U.row(i) = x.u.transpose();
    in.dU.row(i) = x.du.transpose();
    in.tau.row(i) = 10.0 * x.du.transpose();
  }
  return in;
}

Eigen::VectorXd row(const RowMatrixXd& X, int i) { return X.row(i).transpose(); }

Eigen::VectorXd flat(const Eigen::MatrixXd& A) {  // row-major
  Eigen::VectorXd f(A.size());
  for (Eigen::Index r = 0; r < A.rows(); ++r) f.segment(r * A.cols(), A.cols()) = A.row(r);
  return f;
}

TEST(BatchEvaluator, EveryEntryPointEqualsTheSerialLoopBitForBit) {
  for (const char* stem : {"anymal", "panda", "talos_reduced"}) {
    const Model& m = test::shared_model(stem);
    const int N = 37;
    const Inputs in = inputs(m, N, 5);
    // the serial loop
    Data d(m);
    RowMatrixXd fk(N, 24), J(N, 6 * m.nv), tau(N, m.nv), ddu(N, m.nv), M(N, m.nv * m.nv),
        dq(N, m.nv * m.nv), du(N, m.nv * m.nv), aq(N, m.nv * m.nv), au(N, m.nv * m.nv),
        at(N, m.nv * m.nv);
    const std::vector<int> frames = {static_cast<int>(m.frames.size()) - 1, 1};
    for (int i = 0; i < N; ++i) {
      const Eigen::VectorXd q = row(in.Q, i), u = row(in.U, i), a = row(in.dU, i),
                            t = row(in.tau, i);
      forward_kinematics(m, d, q);
      for (int j = 0; j < 2; ++j) {
        const Transform T = frame_placement(m, d, frames[j]);
        fk.row(i).segment<3>(12 * j) = T.r.transpose();
        for (int r = 0; r < 3; ++r) fk.row(i).segment<3>(12 * j + 3 + 3 * r) = T.C.row(r);
      }
      compute_joint_jacobians(m, d, q);
      Matrix6X Jf(6, m.nv);
      frame_jacobian(m, d, frames[0], ReferenceFrame::World, Jf);
      J.row(i) = flat(Jf).transpose();
      tau.row(i) = rnea(m, d, q, u, a).transpose();
      ddu.row(i) = aba(m, d, q, u, t).transpose();
      M.row(i) = flat(crba(m, d, q)).transpose();
      Eigen::MatrixXd A, B, C;
      compute_rnea_derivatives(m, d, q, u, a, A, B);
      dq.row(i) = flat(A).transpose();
      du.row(i) = flat(B).transpose();
      compute_aba_derivatives(m, d, q, u, t, A, B, C);
      aq.row(i) = flat(A).transpose();
      au.row(i) = flat(B).transpose();
      at.row(i) = flat(C).transpose();
    }
    for (const int threads : {1, 2, 3}) {
      BatchEvaluator b(m, threads);
      EXPECT_EQ(b.threads(), threads);
      RowMatrixXd o1, o2, o3;
      b.forward_kinematics(in.Q, frames, o1);
      EXPECT_EQ(o1, fk) << stem << " " << threads;
      b.frame_jacobian(in.Q, frames[0], ReferenceFrame::World, o1);
      EXPECT_EQ(o1, J) << stem << " " << threads;
      b.rnea(in.Q, in.U, in.dU, o1);
      EXPECT_EQ(o1, tau) << stem << " " << threads;
      b.aba(in.Q, in.U, in.tau, o1);
      EXPECT_EQ(o1, ddu) << stem << " " << threads;
      b.crba(in.Q, o1);
      EXPECT_EQ(o1, M) << stem << " " << threads;
      b.rnea_derivatives(in.Q, in.U, in.dU, o1, o2);
      EXPECT_EQ(o1, dq) << stem << " " << threads;
      EXPECT_EQ(o2, du) << stem << " " << threads;
      b.aba_derivatives(in.Q, in.U, in.tau, o1, o2, o3);
      EXPECT_EQ(o1, aq) << stem << " " << threads;
      EXPECT_EQ(o2, au) << stem << " " << threads;
      EXPECT_EQ(o3, at) << stem << " " << threads;
    }
  }
}

TEST(BatchEvaluator, ContactStepEqualsAFreshStepperPerSample) {
  const Model& m = test::shared_model("anymal");
  Environment env;
  env.planes.emplace_back();
  for (const char* f : {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"}) {
    ContactPoint c;
    c.frame = f;
    env.points.push_back(c);
  }
  // standing states with the feet near the ground, random joint velocities
  const int N = 16;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-0.3, 0.3);
  RowMatrixXd Q(N, m.nq), U(N, m.nv), T(N, m.nv);
  Eigen::VectorXd q0 = neutral(m);
  const double posture[12] = {0, 0.4, -0.8, 0, -0.4, 0.8, 0, 0.4, -0.8, 0, -0.4, 0.8};
  for (int k = 0; k < 12; ++k) q0[7 + k] = posture[k];
  q0[2] = 0.485;
  for (int i = 0; i < N; ++i) {
    Q.row(i) = q0.transpose();
    for (int k = 0; k < m.nv; ++k) U(i, k) = uni(rng), T(i, k) = 20.0 * uni(rng);
  }
  RowMatrixXd Qs(N, m.nq), Us(N, m.nv);
  for (int i = 0; i < N; ++i) {
    RigidContactStepper s(m, env);
    Eigen::VectorXd q = row(Q, i), u = row(U, i), t = row(T, i);
    ASSERT_TRUE(s.step(q, u, t, 1e-3));
    Qs.row(i) = q.transpose();
    Us.row(i) = u.transpose();
  }
  for (const int threads : {1, 2}) {
    BatchEvaluator b(m, threads);
    RowMatrixXd Qn, Un;
    Eigen::VectorXi ok;
    EXPECT_THROW(b.contact_step(Q, U, T, 1e-3, Qn, Un, ok), StateError);
    b.set_contact_environment(env);
    b.contact_step(Q, U, T, 1e-3, Qn, Un, ok);
    EXPECT_EQ(ok.sum(), N);
    EXPECT_EQ(Qn, Qs) << threads;
    EXPECT_EQ(Un, Us) << threads;
  }
}

// Once the outputs have their size, a batch call allocates nothing (on any thread).
TEST(BatchEvaluator, RepeatedCallsDoNotAllocate) {
  const Model& m = test::shared_model("anymal");
  const Inputs in = inputs(m, 64, 7);
  BatchEvaluator b(m, 2);
  RowMatrixXd ddu, tau, o1, o2, o3;
  b.aba(in.Q, in.U, in.tau, ddu);
  b.rnea(in.Q, in.U, in.dU, tau);
  b.aba_derivatives(in.Q, in.U, in.tau, o1, o2, o3);
  {
    test::NoAllocGuard guard;
    b.aba(in.Q, in.U, in.tau, ddu);
    b.rnea(in.Q, in.U, in.dU, tau);
    b.aba_derivatives(in.Q, in.U, in.tau, o1, o2, o3);
  }
}

TEST(BatchEvaluator, ErrorsNameTheSampleAndTheShape) {
  const Model& m = test::shared_model("anymal");
  Inputs in = inputs(m, 10, 6);
  BatchEvaluator b(m, 2);
  RowMatrixXd out;
  in.Q(7, 3) = 3.0;  // quaternion off unit norm in sample 7 (the second worker's chunk)
  try {
    b.rnea(in.Q, in.U, in.dU, out);
    FAIL();
  } catch (const DomainError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 7"), std::string::npos) << e.what();
  }
  const RowMatrixXd short_U = in.U.topRows(9);
  EXPECT_THROW(b.rnea(in.Q, short_U, in.dU, out), SizeError);
  const RowMatrixXd narrow = in.Q.leftCols(5);
  EXPECT_THROW(b.crba(narrow, out), SizeError);
  EXPECT_THROW(ThreadPool(-1), DomainError);
}

TEST(ThreadPool, ChunksCoverEveryItemOnce) {
  for (const int threads : {1, 2, 3, 5}) {
    ThreadPool pool(threads);
    for (const int n : {0, 1, 2, 7, 100}) {
      std::vector<int> count(n, 0);
      pool.parallel_for(n, [&](int, int begin, int end) {
        for (int i = begin; i < end; ++i) ++count[i];
      });
      for (int i = 0; i < n; ++i) EXPECT_EQ(count[i], 1) << threads << " " << n << " " << i;
    }
  }
}

}  // namespace
}  // namespace rodyn
