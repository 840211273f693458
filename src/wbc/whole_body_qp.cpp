// The whole-body hierarchical QP (include/rodyn/wbc/whole_body_qp.hpp), x = [u̇; λ], S = [0 I]
// (the n_u = nv − n_a unactuated coordinates first), h = b + g:
//   hard:  [M_u  −J_uᵀ] x = −h_u,   [J_c  0] x = −J̇_c u    (M_u: M's first n_u rows, J_u:  (1)
//          J_c's first n_u columns; M_a, J_a, h_a the actuated rest;  τ = [M_a −J_aᵀ] x + h_a)
//          point k:  (d_j − μ' n)ᵀ λ_k ≤ 0 (j = 1 … F, d_j = cos φ_j t₁ + sin φ_j t₂,
//                    μ' = μ cos(π/F)),  nᵀ λ_k ≥ f_min                                    (2)
//          sole k (frame axes, [F; T]): the same on F with n = e_z, |T_x| ≤ w F_z,
//                    |T_y| ≤ l F_z (centre of pressure in the sole), |T_z| ≤ μ_z F_z       (3)
//          −τ_max − h_a ≤ [M_a  −J_aᵀ] x ≤ τ_max − h_a                                    (4)
//   level i: [W^½ J  0] x = W^½ (ẇ* − J̇ u) (the level's tasks stacked)                     (5)
//   last:    [0  I] x = 0 (least contact force) or [M_a  −J_aᵀ] x = −h_a (least torque)     (6)
#include "rodyn/wbc/whole_body_qp.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/wbc/support_inverse_dynamics.hpp"

namespace rodyn {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// [t1 t2] orthonormal to n
void tangents(const Vector3& n, Vector3& t1, Vector3& t2) {
  const Vector3 a = std::abs(n.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  t1 = (a - n.dot(a) * n).normalized();
  t2 = n.cross(t1);
}

int inequality_rows(const ContactSet& contacts, int facets) {
  int rows = 0;
  for (int k = 0; k < contacts.size(); ++k)
    rows += facets + 1 + (contacts.contact(k).type == ContactType::Surface ? 6 : 0);
  return rows;
}

}  // namespace

WholeBodyQp::WholeBodyQp(const Model& model, const ContactSet& contacts,
                         const WholeBodyQpSettings& settings)
    : model_(model), contacts_(contacts), settings_(settings) {
  if (!model.floating_base)
    throw ModelError("whole-body QP: the model has no floating base (load it with a free-flyer)");
  if (settings_.cone_facets < 3)
    throw DomainError("whole-body QP: cone_facets must be >= 3, got " +
                      std::to_string(settings_.cone_facets));
  if (!(settings_.mu > 0.0) || !std::isfinite(settings_.mu))
    throw DomainError("whole-body QP: mu must be a finite value > 0");
  check_nonnegative("whole-body QP: min_normal_force", settings_.min_normal_force);
  check_nonnegative("whole-body QP: sole_half_length", settings_.sole_half_length);
  check_nonnegative("whole-body QP: sole_half_width", settings_.sole_half_width);
  check_nonnegative("whole-body QP: torsion_mu", settings_.torsion_mu);
  const double nn = settings_.normal.norm();
  if (!(nn > 1e-12) || !std::isfinite(nn))
    throw DomainError("whole-body QP: the contact normal must be non-zero");
  settings_.normal /= nn;
  nv_ = model.nv;
  m_ = contacts.dim();
  const Eigen::MatrixXd S = actuation_selection(model);
  na_ = static_cast<int>(S.rows());
  n_ = nv_ + m_;
  // S = [0 I]: the actuated coordinates are the last n_a (a free-flyer root comes first)
  if (!S.rightCols(na_).isIdentity(0.0) || !S.leftCols(nv_ - na_).isZero(0.0))
    throw ModelError("whole-body QP: the unactuated coordinates must come first");
  tau_ = Eigen::VectorXd::Zero(na_);
  if (settings_.tau_max.size() == 0) settings_.tau_max = model.effort_limit.tail(na_);
  check_size("whole-body QP: tau_max", settings_.tau_max.size(), na_);
  for (Eigen::Index r = 0; r < na_; ++r)
    if (!(settings_.tau_max[r] >= 0.0))
      throw DomainError("whole-body QP: tau_max must be >= 0 (or +inf)");
  build_constraints();
}

// (1) shape, (2)-(4)
void WholeBodyQp::build_constraints() {
  const int nu = nv_ - na_;
  hard_.A = Eigen::MatrixXd::Zero(nu + m_, n_);
  hard_.b = Eigen::VectorXd::Zero(nu + m_);
  const int F = settings_.cone_facets;
  const int rows = inequality_rows(contacts_, F) + na_;
  hard_.C = Eigen::MatrixXd::Zero(rows, n_);
  hard_.l = Eigen::VectorXd::Constant(rows, -kInf);
  hard_.u = Eigen::VectorXd::Constant(rows, kInf);
  const double mu_in = settings_.mu * std::cos(M_PI / F);
  int r = 0;
  for (int k = 0; k < contacts_.size(); ++k) {
    const bool sole = contacts_.contact(k).type == ContactType::Surface;
    const int c = nv_ + contacts_.row(k);  // column of λ_k
    const Vector3 n = sole ? Vector3::UnitZ() : settings_.normal;
    Vector3 t1, t2;
    tangents(n, t1, t2);
    for (int j = 0; j < F; ++j) {
      const double phi = 2.0 * M_PI * j / F;
      const Vector3 d = std::cos(phi) * t1 + std::sin(phi) * t2;
      hard_.C.block<1, 3>(r, c) = (d - mu_in * n).transpose();
      hard_.u[r++] = 0.0;
    }
    hard_.C.block<1, 3>(r, c) = n.transpose();
    hard_.l[r++] = settings_.min_normal_force;
    if (sole) {
      // (3): rows ±T_x − w F_z ≤ 0, ±T_y − l F_z ≤ 0, ±T_z − μ_z F_z ≤ 0
      const double bound[3] = {settings_.sole_half_width, settings_.sole_half_length,
                               settings_.torsion_mu};
      for (int a = 0; a < 3; ++a)
        for (const double sign : {1.0, -1.0}) {
          hard_.C(r, c + 3 + a) = sign;
          hard_.C(r, c + 2) = -bound[a];
          hard_.u[r++] = 0.0;
        }
    }
  }
  torque_row_ = r;  // (4): filled by solve()
}

const HqpResult& WholeBodyQp::solve(const Data& data, const ContactData& cdata,
                                    const std::vector<TaskLevel>& levels) {
  const auto start = std::chrono::steady_clock::now();
  check_size("whole-body QP: contact data (rows)", cdata.m, m_);
  check_size("whole-body QP: contact data (nv)", cdata.nv, nv_);
  check_size("whole-body QP: data.M", data.M.rows(), nv_);
  const int nu = nv_ - na_;
  // (1)
  hard_.A.topLeftCorner(nu, nv_) = data.M.topRows(nu);
  hard_.A.block(0, nv_, nu, m_) = -cdata.J_c.leftCols(nu).transpose();
  hard_.b.head(nu) = -data.nle.head(nu);
  hard_.A.block(nu, 0, m_, nv_) = cdata.J_c;
  hard_.b.tail(m_) = -cdata.dJ_c_u;
  // (4)
  auto T = hard_.C.middleRows(torque_row_, na_);
  T.leftCols(nv_) = data.M.bottomRows(na_);
  T.rightCols(m_) = -cdata.J_c.rightCols(na_).transpose();
  hard_.l.segment(torque_row_, na_) = -settings_.tau_max - data.nle.tail(na_);
  hard_.u.segment(torque_row_, na_) = settings_.tau_max - data.nle.tail(na_);
  // (5), (6)
  const std::size_t p = levels.size() + 1;
  bool same_shape = set_up_ && levels_.size() == p && level_rows_.size() == p;
  levels_.resize(p);
  level_rows_.resize(p);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    int rows = 0;
    for (const MotionTask* t : levels[i]) {
      if (t == nullptr || t->J.cols() != nv_)
        throw SizeError("whole-body QP: a task of level " + std::to_string(i + 1) +
                        " is missing or sized for another model");
      rows += t->rows();
    }
    HqpLevel& L = levels_[i];
    if (L.A.rows() != rows || L.A.cols() != n_) {
      L.A = Eigen::MatrixXd::Zero(rows, n_);
      L.b = Eigen::VectorXd::Zero(rows);
    }
    int r = 0;
    for (const MotionTask* t : levels[i]) {
      for (int j = 0; j < t->rows(); ++j) {
        const double w = std::sqrt(std::max(0.0, t->weight[j]));
        L.A.row(r + j).head(nv_) = w * t->J.row(j);
        L.b[r + j] = w * (t->dw[j] - t->dJ_u[j]);
      }
      r += t->rows();
    }
    same_shape = same_shape && level_rows_[i] == rows;
    level_rows_[i] = rows;
  }
  HqpLevel& last = levels_.back();
  const bool least_force = settings_.distribution == WbcDistribution::LeastContactForce;
  const int rows_last = least_force ? m_ : na_;
  if (last.A.rows() != rows_last) {
    last.A = Eigen::MatrixXd::Zero(rows_last, n_);
    last.b = Eigen::VectorXd::Zero(rows_last);
    if (least_force) last.A.rightCols(m_).setIdentity();
  }
  if (!least_force) {  // τ = [M_a −J_aᵀ] x + h_a → 0
    last.A = T;
    last.b = -data.nle.tail(na_);
  }
  same_shape = same_shape && level_rows_.back() == rows_last;
  level_rows_.back() = rows_last;
  if (same_shape) {
    hqp_.update(hard_, levels_);
  } else {
    hqp_.setup(n_, hard_, levels_, settings_.hqp);
    set_up_ = true;
  }
  const HqpResult& result = hqp_.solve();
  if (result.status == QpStatus::Optimal) {
    tau_.noalias() = data.M.bottomRows(na_) * result.x.head(nv_);
    tau_.noalias() -= cdata.J_c.rightCols(na_).transpose() * result.x.segment(nv_, m_);
    tau_ += data.nle.tail(na_);
  }
  solve_time_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

double WholeBodyQp::cone_usage() const {
  const Eigen::VectorXd& x = hqp_.result().x;
  double worst = 0.0;
  for (int k = 0; k < contacts_.size(); ++k) {
    const bool sole = contacts_.contact(k).type == ContactType::Surface;
    const Vector3 n = sole ? Vector3::UnitZ() : settings_.normal;
    const Vector3 f = x.segment<3>(nv_ + contacts_.row(k));
    const double fn = n.dot(f);
    const double ft = (f - fn * n).norm();
    // an unloaded contact (both parts at the solver's rounding) uses nothing of its cone
    const double tiny = 1e-9 * std::max(1.0, f.norm());
    if (fn > tiny) worst = std::max(worst, ft / (settings_.mu * fn));
    else if (ft > tiny) worst = kInf;
  }
  return worst;
}

double WholeBodyQp::inequality_violation() const {
  const Eigen::VectorXd Cx = hard_.C * hqp_.result().x;
  double worst = 0.0;
  for (Eigen::Index r = 0; r < Cx.size(); ++r)
    worst = std::max({worst, hard_.l[r] - Cx[r], Cx[r] - hard_.u[r]});
  return worst;
}

}  // namespace rodyn
