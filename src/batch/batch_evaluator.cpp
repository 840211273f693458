// Batch evaluation (include/rodyn/batch/batch_evaluator.hpp). Each worker owns a Data, the
// per-sample vectors and matrices it maps its rows into (sized once), and a contact stepper;
// the samples of a chunk are computed by the same calls as the serial API.
#include "rodyn/batch/batch_evaluator.hpp"

#include <string>

#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/dynamics/rnea_derivatives.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"

namespace rodyn {

struct BatchEvaluator::Worker {
  Data data;
  Eigen::VectorXd q, u, x;  // one sample's rows
  Eigen::MatrixXd A, B, C;  // nv×nv outputs
  Matrix6X J;               // 6×nv
  std::unique_ptr<RigidContactStepper> stepper;
  explicit Worker(const Model& m)
      : data(m),
        q(m.nq),
        u(m.nv),
        x(m.nv),
        A(m.nv, m.nv),
        B(m.nv, m.nv),
        C(m.nv, m.nv),
        J(Matrix6X::Zero(6, m.nv)) {}
};

namespace {

void check_rows(const char* what, const RowMatrixXd& X, Eigen::Index rows, Eigen::Index cols) {
  if (X.cols() != cols)
    throw SizeError(std::string("batch: ") + what + ": expected " + std::to_string(cols) +
                    " columns, got " + std::to_string(X.cols()));
  if (X.rows() != rows)
    throw SizeError(std::string("batch: ") + what + ": expected " + std::to_string(rows) +
                    " rows (one per sample), got " + std::to_string(X.rows()));
}

template <class Row>
void load(const Row& row, Eigen::VectorXd& v) {
  v = row.transpose();
}

// a nv×nv matrix into a row (row-major)
template <class Row>
void store(const Eigen::MatrixXd& A, Row&& row) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index r = 0; r < n; ++r) row.segment(r * A.cols(), A.cols()) = A.row(r);
}

}  // namespace

BatchEvaluator::BatchEvaluator(SharedModel model, int threads)
    : model_(std::move(model)), pool_(threads) {
  if (!model_) throw StateError("BatchEvaluator: no model");
  for (int w = 0; w < pool_.threads(); ++w) workers_.push_back(std::make_unique<Worker>(*model_));
}

BatchEvaluator::~BatchEvaluator() = default;

// Runs body(worker, i) for every sample, naming the sample in any error.
template <class Body>
void BatchEvaluator::run(int n, Body&& body) {
  pool_.parallel_for(n, [&](int w, int begin, int end) {
    Worker& k = *workers_[w];
    for (int i = begin; i < end; ++i) {
      try {
        body(k, i);
      } catch (const SingularInertiaError& e) {
        throw SingularInertiaError("sample " + std::to_string(i) + ": " + e.what(), e.joint());
      } catch (const SizeError& e) {
        throw SizeError("sample " + std::to_string(i) + ": " + e.what());
      } catch (const DomainError& e) {
        throw DomainError("sample " + std::to_string(i) + ": " + e.what());
      }
    }
  });
}

void BatchEvaluator::forward_kinematics(const RowMatrixXd& Q, const std::vector<int>& frames,
                                        RowMatrixXd& out) {
  const Model& m = *model_;
  const Eigen::Index N = Q.rows();
  check_rows("Q", Q, N, m.nq);
  for (const int f : frames)
    if (f < 0 || f >= static_cast<int>(m.frames.size()))
      throw SizeError("batch: frame index " + std::to_string(f) + " out of range");
  out.resize(N, 12 * static_cast<Eigen::Index>(frames.size()));
  run(static_cast<int>(N), [&](Worker& k, int i) {
    load(Q.row(i), k.q);
    rodyn::forward_kinematics(m, k.data, k.q);
    for (std::size_t j = 0; j < frames.size(); ++j) {
      const Transform T = frame_placement(m, k.data, frames[j]);
      auto row = out.row(i).segment(12 * static_cast<Eigen::Index>(j), 12);
      row.head<3>() = T.r.transpose();
      for (int r = 0; r < 3; ++r) row.segment<3>(3 + 3 * r) = T.C.row(r);
    }
  });
}

void BatchEvaluator::frame_jacobian(const RowMatrixXd& Q, int frame, ReferenceFrame rf,
                                    RowMatrixXd& out) {
  const Model& m = *model_;
  const Eigen::Index N = Q.rows();
  check_rows("Q", Q, N, m.nq);
  m.frames.at(static_cast<std::size_t>(frame));  // range check (std::out_of_range → below)
  out.resize(N, 6 * m.nv);
  run(static_cast<int>(N), [&](Worker& k, int i) {
    load(Q.row(i), k.q);
    compute_joint_jacobians(m, k.data, k.q);
    rodyn::frame_jacobian(m, k.data, frame, rf, k.J);
    for (int r = 0; r < 6; ++r) out.row(i).segment(r * m.nv, m.nv) = k.J.row(r);
  });
}

// The (Q, U, X) calls: checks the three arrays (X named `x_name`), then body(worker, i) with the
// worker's q, u, x holding sample i.
template <class Body>
void BatchEvaluator::each_state(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& X,
                                const char* x_name, Body&& body) {
  const Model& m = *model_;
  const Eigen::Index N = Q.rows();
  check_rows("Q", Q, N, m.nq);
  check_rows("U", U, N, m.nv);
  check_rows(x_name, X, N, m.nv);
  run(static_cast<int>(N), [&](Worker& k, int i) {
    load(Q.row(i), k.q);
    load(U.row(i), k.u);
    load(X.row(i), k.x);
    body(k, i);
  });
}

void BatchEvaluator::rnea(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& dU,
                          RowMatrixXd& tau) {
  const Model& m = *model_;
  tau.resize(Q.rows(), m.nv);
  each_state(Q, U, dU, "dU", [&](Worker& k, int i) {
    tau.row(i) = rodyn::rnea(m, k.data, k.q, k.u, k.x).transpose();
  });
}

void BatchEvaluator::aba(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& tau,
                         RowMatrixXd& dU) {
  const Model& m = *model_;
  dU.resize(Q.rows(), m.nv);
  each_state(Q, U, tau, "tau", [&](Worker& k, int i) {
    dU.row(i) = rodyn::aba(m, k.data, k.q, k.u, k.x).transpose();
  });
}

void BatchEvaluator::crba(const RowMatrixXd& Q, RowMatrixXd& M) {
  const Model& m = *model_;
  const Eigen::Index N = Q.rows();
  check_rows("Q", Q, N, m.nq);
  M.resize(N, m.nv * m.nv);
  run(static_cast<int>(N), [&](Worker& k, int i) {
    load(Q.row(i), k.q);
    store(rodyn::crba(m, k.data, k.q), M.row(i));
  });
}

void BatchEvaluator::rnea_derivatives(const RowMatrixXd& Q, const RowMatrixXd& U,
                                      const RowMatrixXd& dU, RowMatrixXd& dtau_dq,
                                      RowMatrixXd& dtau_du) {
  const Model& m = *model_;
  dtau_dq.resize(Q.rows(), m.nv * m.nv);
  dtau_du.resize(Q.rows(), m.nv * m.nv);
  each_state(Q, U, dU, "dU", [&](Worker& k, int i) {
    compute_rnea_derivatives(m, k.data, k.q, k.u, k.x, k.A, k.B);
    store(k.A, dtau_dq.row(i));
    store(k.B, dtau_du.row(i));
  });
}

void BatchEvaluator::aba_derivatives(const RowMatrixXd& Q, const RowMatrixXd& U,
                                     const RowMatrixXd& tau, RowMatrixXd& ddu_dq,
                                     RowMatrixXd& ddu_du, RowMatrixXd& ddu_dtau) {
  const Model& m = *model_;
  ddu_dq.resize(Q.rows(), m.nv * m.nv);
  ddu_du.resize(Q.rows(), m.nv * m.nv);
  ddu_dtau.resize(Q.rows(), m.nv * m.nv);
  each_state(Q, U, tau, "tau", [&](Worker& k, int i) {
    compute_aba_derivatives(m, k.data, k.q, k.u, k.x, k.A, k.B, k.C);
    store(k.A, ddu_dq.row(i));
    store(k.B, ddu_du.row(i));
    store(k.C, ddu_dtau.row(i));
  });
}

void BatchEvaluator::set_contact_environment(const Environment& environment,
                                             TimeSteppingOptions options) {
  for (auto& w : workers_)
    w->stepper = std::make_unique<RigidContactStepper>(*model_, environment, options);
}

void BatchEvaluator::contact_step(const RowMatrixXd& Q, const RowMatrixXd& U,
                                  const RowMatrixXd& tau, double h, RowMatrixXd& Q_next,
                                  RowMatrixXd& U_next, Eigen::VectorXi& ok) {
  const Model& m = *model_;
  if (!workers_.front()->stepper)
    throw StateError("batch: contact_step needs set_contact_environment first");
  Q_next.resize(Q.rows(), m.nq);
  U_next.resize(Q.rows(), m.nv);
  ok.resize(Q.rows());
  each_state(Q, U, tau, "tau", [&](Worker& k, int i) {
    k.stepper->reset();  // each sample from a cold stepper: independent of the split
    ok[i] = k.stepper->step(k.q, k.u, k.x, h) ? 1 : 0;
    Q_next.row(i) = k.q.transpose();
    U_next.row(i) = k.u.transpose();
  });
}

}  // namespace rodyn
