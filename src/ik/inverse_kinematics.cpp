// Numerical IK (algorithm of [RD: 2.7], notation of include/rodyn/ik/inverse_kinematics.hpp).
//   repeat:  FK + J(q);  Δχ = [Δr; Δφ] (target rows);  stop when both errors ≤ tol     (1)
//            Δu = step(J_A, Δχ)   J_A = J with the frozen columns zeroed (active set)  (2)
//            freeze coordinates at a bound whose Δu points outward; redo (2)          (3)
//            Δu ← Δu · min(1, max_step/‖Δu‖∞);  q ← clamp(integrate(q, Δu))           (4)
//   attempts: q_seed, then random_configuration(rng(seed)) until converged            (5)
// The notes' update q ← q + k J⁺ Δχ is (2) for NewtonRaphson; integrate() makes it valid for
// a free-flyer base (q has the quaternion, Δu the 6 base velocities).

#include "rodyn/ik/inverse_kinematics.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/rotation.hpp"
#include "rodyn/math/so3.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace {

struct Attempt {
  Eigen::VectorXd q;
  double pos = 0.0, ori = 0.0, sigma_min = 0.0;
  bool converged = false, stalled = false;
  int iterations = 0;
};

double scaled_error(const Attempt& a, const IkOptions& o) {
  return std::max(a.pos / o.position_tolerance, a.ori / o.orientation_tolerance);
}

void check_options(const IkOptions& o) {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (o.max_iterations < 1) throw DomainError("options.max_iterations: expected >= 1");
  if (!positive(o.position_tolerance) || !positive(o.orientation_tolerance))
    throw DomainError("options: tolerances must be finite and > 0");
  if (!positive(o.step_scale) || o.step_scale > 1.0)
    throw DomainError("options.step_scale: expected k in (0, 1]");
  if (!(o.alpha >= 0.0) || !std::isfinite(o.alpha))
    throw DomainError("options.alpha: expected a finite value >= 0");
  if (!(o.max_step >= 0.0) || !(o.min_step >= 0.0) || !(o.rank_tol >= 0.0) ||
      !(o.singular_tol >= 0.0))
    throw DomainError("options: max_step, min_step, rank_tol, singular_tol must be >= 0");
  if (o.max_restarts < 0) throw DomainError("options.max_restarts: expected >= 0");
  if (!(o.error_scale >= 0.0) || !std::isfinite(o.error_scale))
    throw DomainError("options.error_scale: expected a finite value >= 0");
  if (o.stall_iterations < 1) throw DomainError("options.stall_iterations: expected >= 1");
  damping_lambda(o.damping, 0.0);  // validates the damping parameters
}

class Solver {
 public:
  Solver(const Model& model, Data& data, int frame, const IkTarget& target, const IkOptions& o)
      : model_(model), data_(data), frame_(frame), target_(target), o_(o), J6_(6, model.nv) {
    rows_ = target.mode == IkTargetMode::Pose ? 6 : 3;
    row0_ = target.mode == IkTargetMode::Orientation ? 3 : 0;
    J_.resize(rows_, model.nv);
    e_.resize(rows_);
    for (int i = 1; i < model.nbodies; ++i) {
      if (model.nq_joint[i] != 1) continue;
      const int iq = model.idx_q[i];
      if (std::isfinite(model.lower_position_limit[iq]) ||
          std::isfinite(model.upper_position_limit[iq])) {
        iq_of_v_.push_back({model.idx_v[i], iq});
      }
    }
  }

  // (1) at q: errors, Jacobian, e_
  void evaluate(const Eigen::VectorXd& q, Attempt& a) {
    compute_joint_jacobians(model_, data_, q);
    frame_jacobian(model_, data_, frame_, ReferenceFrame::World, J6_);
    const Transform T = frame_placement(model_, data_, frame_);
    Vector6 e6;
    e6.head<3>() = target_.I_r_star - T.r;
    e6.tail<3>() = boxminus(target_.C_star, T.C);
    a.pos = target_.mode == IkTargetMode::Orientation ? 0.0 : e6.head<3>().norm();
    a.ori = target_.mode == IkTargetMode::Position ? 0.0 : e6.tail<3>().norm();
    e_ = e6.segment(row0_, rows_);
    J_ = J6_.middleRows(row0_, rows_);
    a.converged = a.pos <= o_.position_tolerance && a.ori <= o_.orientation_tolerance;
  }

  double sigma_min_of(const Eigen::MatrixXd& J) const {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    const auto& s = svd.singularValues();
    return s.size() < rows_ ? 0.0 : s[s.size() - 1];
  }

  // (2) step for the Jacobian J_A
  Eigen::VectorXd step(const Eigen::MatrixXd& J_A, double* sigma_min) const {
    switch (o_.method) {
      case IkMethod::NewtonRaphson: {
        PinvInfo info;
        Eigen::VectorXd du = o_.step_scale * (pseudo_inverse(J_A, o_.rank_tol, &info) * e_);
        *sigma_min = J_A.rows() > J_A.cols() ? 0.0 : info.sigma_min;
        return du;
      }
      case IkMethod::DampedLeastSquares: {
        PinvInfo info;
        Damping damping = o_.damping;
        if (o_.error_scale > 0.0) {
          // λ = λ_rule · min(1, ‖Δχ‖/error_scale): scale the rule's λ parameters
          const double f = std::min(1.0, e_.norm() / o_.error_scale);
          damping.lambda *= f;
          damping.lambda_max *= f;
        }
        Eigen::VectorXd du = o_.step_scale *
                             (damped_pseudo_inverse(J_A, damping, kPinvRankTolerance, &info) * e_);
        *sigma_min = J_A.rows() > J_A.cols() ? 0.0 : info.sigma_min;
        return du;
      }
      case IkMethod::JacobianTranspose: {
        const Eigen::VectorXd g = J_A.transpose() * e_;
        double alpha = o_.alpha;
        if (alpha == 0.0) {
          // Buss: α minimizing ‖Δχ − α J Jᵀ Δχ‖
          const Eigen::VectorXd JJte = J_A * g;
          const double den = JJte.squaredNorm();
          alpha = den > 0.0 ? e_.dot(JJte) / den : 0.0;
        }
        *sigma_min = -1.0;  // computed lazily by the caller when needed
        return alpha * g;
      }
    }
    return Eigen::VectorXd::Zero(model_.nv);
  }

  Attempt run(Eigen::VectorXd q) {
    Attempt a;
    if (o_.respect_joint_limits) q = clamp_to_limits(model_, q);
    double best_err = std::numeric_limits<double>::infinity();
    int since_best = 0;
    for (;;) {
      evaluate(q, a);
      a.q = q;
      if (a.converged || a.iterations >= o_.max_iterations) break;
      // stall detection: ‖Δχ‖ has not decreased by a relative 1e-9 for stall_iterations
      const double err = e_.norm();
      if (err < best_err * (1.0 - 1e-9)) {
        best_err = err;
        since_best = 0;
      } else if (++since_best >= o_.stall_iterations) {
        a.stalled = true;
        break;
      }
      ++a.iterations;
      // (2)-(3)
      Eigen::MatrixXd J_A = J_;
      double sigma = 0.0;
      Eigen::VectorXd du = step(J_A, &sigma);
      if (o_.respect_joint_limits) {
        for (int pass = 0; pass < model_.nv; ++pass) {
          bool changed = false;
          for (const auto& [iv, iq] : iq_of_v_) {
            if (J_A.col(iv).isZero(0.0)) continue;
            const double lo = model_.lower_position_limit[iq], hi = model_.upper_position_limit[iq];
            const double eps = 1e-12 * std::max(1.0, std::abs(q[iq]));
            if ((q[iq] <= lo + eps && du[iv] < 0.0) || (q[iq] >= hi - eps && du[iv] > 0.0)) {
              J_A.col(iv).setZero();
              changed = true;
            }
          }
          if (!changed) break;
          du = step(J_A, &sigma);
        }
      }
      a.sigma_min = sigma >= 0.0 ? sigma : sigma_min_of(J_A);
      // (4)
      const double du_max = du.lpNorm<Eigen::Infinity>();
      if (o_.max_step > 0.0 && du_max > o_.max_step) du *= o_.max_step / du_max;
      Eigen::VectorXd q_next = integrate(model_, q, du);
      if (o_.respect_joint_limits) q_next = clamp_to_limits(model_, q_next);
      const double moved = difference(model_, q, q_next).lpNorm<Eigen::Infinity>();
      q = q_next;
      if (!(moved > o_.min_step)) {
        evaluate(q, a);
        a.q = q;
        a.stalled = !a.converged;
        break;
      }
    }
    if (o_.method == IkMethod::JacobianTranspose || a.iterations == 0)
      a.sigma_min = sigma_min_of(J_);
    return a;
  }

 private:
  const Model& model_;
  Data& data_;
  int frame_;
  const IkTarget& target_;
  const IkOptions& o_;
  Matrix6X J6_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd e_;
  int rows_ = 6, row0_ = 0;
  std::vector<std::pair<int, int>> iq_of_v_;  // (idx_v, idx_q) of limited 1-dof coordinates
};

}  // namespace

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::Converged: return "Converged";
    case IkStatus::MaxIterations: return "MaxIterations";
    case IkStatus::Unreachable: return "Unreachable";
    case IkStatus::Singular: return "Singular";
  }
  return "?";
}

IkResult solve_ik(const Model& model, Data& data, int frame, const IkTarget& target,
                  const Eigen::VectorXd& q_seed, const IkOptions& options) {
  if (frame < 0 || frame >= static_cast<int>(model.frames.size()))
    throw SizeError("frame: expected an index in [0, " + std::to_string(model.frames.size()) +
                    "), got " + std::to_string(frame));
  check_configuration(model, q_seed, "q_seed");
  check_finite("target.I_r_star", target.I_r_star);
  check_rotation_matrix("target.C_star", target.C_star);
  check_options(options);

  Solver solver(model, data, frame, target, options);
  std::mt19937_64 rng(options.seed);
  IkResult result;
  Attempt best;
  bool have_best = false;
  bool all_stalled = true;
  Attempt last;
  // (5)
  for (int k = 0; k <= options.max_restarts; ++k) {
    const Eigen::VectorXd q0 = k == 0 ? normalize(model, q_seed) : random_configuration(model, rng);
    last = solver.run(q0);
    result.iterations += last.iterations;
    result.attempts = k + 1;
    all_stalled = all_stalled && last.stalled;
    if (!have_best || scaled_error(last, options) < scaled_error(best, options)) {
      best = last;
      have_best = true;
    }
    if (last.converged) break;
  }
  result.q = best.q;
  result.position_error = best.pos;
  result.orientation_error = best.ori;
  result.sigma_min = best.sigma_min;
  if (best.converged) {
    result.status = IkStatus::Converged;
  } else if (all_stalled) {
    result.status = options.method == IkMethod::NewtonRaphson &&
                            best.sigma_min < options.singular_tol
                        ? IkStatus::Singular
                        : IkStatus::Unreachable;
  } else {
    result.status = IkStatus::MaxIterations;
  }
  forward_kinematics(model, data, result.q);
  return result;
}

}  // namespace rodyn
