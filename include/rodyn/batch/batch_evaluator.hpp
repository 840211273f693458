#pragma once
/// Batch evaluation of the hot algorithms over N states on a thread pool: one const Model
/// shared by every worker, one Data (and one contact stepper) per worker, no heap allocation
/// in the per-sample loop, results bit-identical to the serial loop (each sample is computed
/// exactly as the single call computes it, whatever the worker). Inputs and outputs are
/// row-major N × k arrays, one sample per row (what NumPy hands over):
///   forward kinematics   Q (N×nq) → frame placements (N × 12 per frame: p, then R row-major)
///   Jacobian             Q → J of one frame (N × 6 nv, the 6×nv matrix row-major)
///   rnea / aba           (Q, U, U̇ or τ) → τ or u̇ (N × nv)
///   crba                 Q → M (N × nv², row-major)
///   derivatives          ∂τ/∂q, ∂τ/∂u of rnea; ∂u̇/∂q, ∂u̇/∂u, M⁻¹ of aba (N × nv² each)
///   contact step         (Q, U, τ) → (Q⁺, U⁺) after one rigid-contact time step h, each
///                        sample from a cold stepper (no warm start carried across samples)
/// Ref: docs/batch.md.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "rodyn/batch/thread_pool.hpp"
#include "rodyn/math/reference_frame.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/shared_model.hpp"
#include "rodyn/sim/time_stepping.hpp"

namespace rodyn {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class BatchEvaluator {
 public:
  /// threads: as ThreadPool (0: the hardware's count).
  explicit BatchEvaluator(SharedModel model, int threads = 0);
  BatchEvaluator(const Model& model, int threads = 0) : BatchEvaluator(share(model), threads) {}
  ~BatchEvaluator();

  int threads() const { return pool_.threads(); }
  const Model& model() const { return *model_; }

  /// Each call: @throws SizeError (a row length or a row count that differs), DomainError
  /// (non-finite input, quaternion off unit norm: "sample 17: …"), SingularInertiaError (aba).
  /// The outputs are resized to N rows (allocation only when their size changes).
  void forward_kinematics(const RowMatrixXd& Q, const std::vector<int>& frames, RowMatrixXd& out);
  void frame_jacobian(const RowMatrixXd& Q, int frame, ReferenceFrame rf, RowMatrixXd& out);
  void rnea(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& dU, RowMatrixXd& tau);
  void aba(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& tau, RowMatrixXd& dU);
  void crba(const RowMatrixXd& Q, RowMatrixXd& M);
  void rnea_derivatives(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& dU,
                        RowMatrixXd& dtau_dq, RowMatrixXd& dtau_du);
  void aba_derivatives(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& tau,
                       RowMatrixXd& ddu_dq, RowMatrixXd& ddu_du, RowMatrixXd& ddu_dtau);
  /// Sets the environment of contact_step (a stepper per worker is built here).
  /// @throws as RigidContactStepper
  void set_contact_environment(const Environment& environment, TimeSteppingOptions options = {});
  /// One rigid-contact step of every sample; ok(i) = 1 where the step succeeded (else the row
  /// of Q⁺, U⁺ is the input's).
  void contact_step(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& tau, double h,
                    RowMatrixXd& Q_next, RowMatrixXd& U_next, Eigen::VectorXi& ok);

 private:
  struct Worker;
  template <class Body>
  void run(int n, Body&& body);
  template <class Body>
  void each_state(const RowMatrixXd& Q, const RowMatrixXd& U, const RowMatrixXd& X,
                  const char* x_name, Body&& body);

  SharedModel model_;
  ThreadPool pool_;
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace rodyn
