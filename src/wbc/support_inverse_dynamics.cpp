// Floating-base inverse dynamics (include/rodyn/wbc/support_inverse_dynamics.hpp).
//   EoM:  h := M u̇* + b + g = Sᵀ τ + J_cᵀ λ,   S = [0 I],   J_c = [J_c,b  J_c,j]          (1)
//   A τ = c  with  A = N_cᵀ Sᵀ,  c = N_cᵀ h:  N_cᵀ J_cᵀ = 0 removes λ, and
//   ker N_cᵀ = range J_cᵀ, so A τ = c ⇔ ∃ λ: (1). Least ‖τ‖ over (1) is then A⁺ c.          (2)
//   N_cᵀ = I − J_cᵀ W,  W = Λ_c J_c M⁻¹ = Λ_c Pᵀ,  P = M⁻¹ J_cᵀ = Bᵀ Zᵀ  (M⁻¹ = Bᵀ B)       (3)
//   λ = W (h − Sᵀ τ)   (J_c M⁻¹ applied to (1), solved with Λ_c)                          (4)
//   base rows of (1):  J_c,bᵀ λ = h_b;  J_c,bᵀ = U Σ Vᵀ (V = [V_r V_n], full),
//   λ = V μ,  μ_r = Σ_r⁻¹ U_rᵀ h_b  (fixed),  μ_n free;  least ‖λ‖: μ_n = 0                 (5)
//   weighted:  min ½ ‖h_j − J_c,jᵀ λ‖²_{W_τ} + ½ ‖λ‖²_{W_λ}  over μ_n:
//   (V_nᵀ H V_n) μ_n = V_nᵀ (g − H V_r μ_r),  H = J_c,j W_τ J_c,jᵀ + W_λ,  g = J_c,j W_τ h_j  (6)
//   joint rows of (1):  τ = h_j − J_c,jᵀ λ                                                   (7)
// The reduced system (6) is solved as the m×m system with identity in the r fixed rows and
// columns, so that its Cholesky factor keeps one size whatever the rank r.
#include "rodyn/wbc/support_inverse_dynamics.hpp"

#include <cmath>

#include "contact/internal/contact_operator.hpp"
#include "rodyn/contact/contact_jacobian.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/rnea.hpp"

namespace rodyn {

namespace {

constexpr unsigned kThin = Eigen::ComputeThinU | Eigen::ComputeThinV;
constexpr unsigned kThinUFullV = Eigen::ComputeThinU | Eigen::ComputeFullV;

// Number of singular values above tolerance · σ_max.
int numerical_rank(const Eigen::VectorXd& sigma, double tolerance) {
  if (sigma.size() == 0 || !(sigma(0) > 0.0)) return 0;
  int r = 0;
  while (r < sigma.size() && sigma(r) > tolerance * sigma(0)) ++r;
  return r;
}

void check_weights(const char* what, const Eigen::VectorXd& w, Eigen::Index expected) {
  if (w.size() == 0) return;
  check_size(what, w.size(), expected);
  check_finite(what, w);
  if (!(w.array() > 0.0).all())
    throw DomainError(std::string(what) + ": every weight must be > 0, got min " +
                      format_number(w.minCoeff()));
}

void check_options(const SupportInverseDynamicsOptions& o, const SupportInverseDynamicsData& sid) {
  if (!(o.rank_tolerance >= 0.0) || !std::isfinite(o.rank_tolerance))
    check_nonnegative("support inverse dynamics: rank_tolerance", o.rank_tolerance);
  if (o.tau0.size() != 0) check_vector("support inverse dynamics: tau0", o.tau0, sid.na);
  check_weights("support inverse dynamics: torque_weights", o.torque_weights, sid.na);
  check_weights("support inverse dynamics: force_weights", o.force_weights, sid.m);
}

// (2)-(4): the course formula; needs Λ_c.
void minimum_torque(const Model& model, Data& data, const ContactSet& contacts, ContactData& cdata,
                    SupportInverseDynamicsData& sid, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const SupportInverseDynamicsOptions& o) {
  SupportInverseDynamicsData::Workspace& w = sid.work;
  ContactData::Workspace& cw = cdata.work;
  const int nb = sid.nb, na = sid.na, m = sid.m;
  crba(model, data, q);
  // (3): G = J_c M⁻¹ J_cᵀ = Z Zᵀ = Λ_c⁻¹, P = Bᵀ Zᵀ, W = Λ_c Pᵀ
  internal::factor_contact_operator(
      model, data, contacts, cdata, 0.0, "support inverse dynamics (minimum torque needs Λ_c)",
      "the minimum_contact_force and weighted distributions handle redundant contacts");
  if (m > 0) {
    w.P = cw.Z.transpose();
    for (int k = 0; k < m; ++k) cw.M_factor.apply_Bt(w.P.col(k));
    w.W = w.P.transpose();
    cw.llt_G.solveInPlace(w.W);
  }
  // (2): A = (I − J_cᵀ W) Sᵀ, c = h − J_cᵀ (W h)
  if (m > 0) {
    w.A.noalias() = -cdata.J_c.transpose() * w.W.rightCols(na);
    w.s.noalias() = w.W * sid.h;
    w.c = sid.h;
    w.c.noalias() -= cdata.J_c.transpose() * w.s;
  } else {
    w.A.setZero();
    w.c = sid.h;
  }
  for (int i = 0; i < na; ++i) w.A(nb + i, i) += 1.0;
  w.svd_A.compute(w.A, kThin);
  const int r = numerical_rank(w.svd_A.singularValues(), o.rank_tolerance);
  sid.rank = r;
  // τ = V_r Σ_r⁻¹ U_rᵀ c
  w.t.head(r).noalias() = w.svd_A.matrixU().leftCols(r).transpose() * w.c;
  w.t.head(r).array() /= w.svd_A.singularValues().head(r).array();
  sid.tau.noalias() = w.svd_A.matrixV().leftCols(r) * w.t.head(r);
  // + 𝒩(A) τ₀ = τ₀ − V_r V_rᵀ τ₀
  if (o.tau0.size() != 0) {
    sid.tau += o.tau0;
    w.t.head(r).noalias() = w.svd_A.matrixV().leftCols(r).transpose() * o.tau0;
    sid.tau.noalias() -= w.svd_A.matrixV().leftCols(r) * w.t.head(r);
  }
  // (4)
  if (m > 0) {
    w.e = sid.h;
    w.e.tail(na) -= sid.tau;
    sid.lambda.noalias() = w.W * w.e;
  }
}

// (5)-(7): the base rows fix part of λ, the rest by least ‖λ‖ or the weighted norm.
void base_rows_distribution(const ContactData& cdata, SupportInverseDynamicsData& sid,
                            const SupportInverseDynamicsOptions& o) {
  SupportInverseDynamicsData::Workspace& w = sid.work;
  const int nb = sid.nb, na = sid.na, m = sid.m;
  const bool weighted = o.distribution == ForceDistribution::Weighted;
  int r = 0;
  if (m > 0 && nb > 0) {
    // (5)
    w.Jb = cdata.J_c.leftCols(nb).transpose();
    w.svd_b.compute(w.Jb, kThinUFullV);
    r = numerical_rank(w.svd_b.singularValues(), o.rank_tolerance);
    w.V = w.svd_b.matrixV();
    w.mu.head(r).noalias() = w.svd_b.matrixU().leftCols(r).transpose() * sid.h.head(nb);
    w.mu.head(r).array() /= w.svd_b.singularValues().head(r).array();
  }
  sid.rank = r;
  if (m > 0 && weighted && r < m) {
    // (6): H, g with the scaled joint block J_c,j W_τ in W's last n_a columns
    if (o.torque_weights.size() != 0)
      w.W.rightCols(na) = cdata.J_c.rightCols(na) * o.torque_weights.asDiagonal();
    else w.W.rightCols(na) = cdata.J_c.rightCols(na);
    w.H.noalias() = w.W.rightCols(na) * cdata.J_c.rightCols(na).transpose();
    if (o.force_weights.size() != 0) w.H.diagonal() += o.force_weights;
    else w.H.diagonal().array() += 1.0;
    w.g.noalias() = w.W.rightCols(na) * sid.h.tail(na);
    // s = g − H λ_p,  λ_p = V_r μ_r
    w.s.noalias() = w.V.leftCols(r) * w.mu.head(r);
    w.g.noalias() -= w.H * w.s;
    w.HV.noalias() = w.H * w.V;
    w.H.noalias() = w.V.transpose() * w.HV;
    w.H.topRows(r).setZero();
    w.H.leftCols(r).setZero();
    w.H.topLeftCorner(r, r).setIdentity();
    w.s.noalias() = w.V.transpose() * w.g;
    w.s.head(r).setZero();
    w.llt_H.compute(w.H);
    w.llt_H.solveInPlace(w.s);
    w.mu.tail(m - r) = w.s.tail(m - r);
  } else if (m > 0) {
    w.mu.tail(m - r).setZero();
  }
  if (m > 0) sid.lambda.noalias() = w.V * w.mu;
  // (7)
  sid.tau = sid.h.tail(na);
  if (m > 0) sid.tau.noalias() -= cdata.J_c.rightCols(na).transpose() * sid.lambda;
}

}  // namespace

Eigen::MatrixXd actuation_selection(const Model& model) {
  const int nb = model.floating_base ? 6 : 0;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(model.nv - nb, model.nv);
  S.rightCols(model.nv - nb).setIdentity();
  return S;
}

const char* to_string(ForceDistribution distribution) {
  switch (distribution) {
    case ForceDistribution::MinimumTorque: return "minimum_torque";
    case ForceDistribution::MinimumContactForce: return "minimum_contact_force";
    case ForceDistribution::Weighted: return "weighted";
  }
  return "unknown";
}

ForceDistribution parse_force_distribution(const std::string& name) {
  for (ForceDistribution d : {ForceDistribution::MinimumTorque,
                              ForceDistribution::MinimumContactForce, ForceDistribution::Weighted})
    if (name == to_string(d)) return d;
  throw NameError("unknown force distribution '" + name +
                  "' (known: minimum_torque, minimum_contact_force, weighted)");
}

SupportInverseDynamicsData::SupportInverseDynamicsData(const Model& model,
                                                       const ContactSet& contacts)
    : nv(model.nv),
      na(model.floating_base ? model.nv - 6 : model.nv),
      nb(model.floating_base ? 6 : 0),
      m(contacts.dim()),
      tau(Eigen::VectorXd::Zero(na)),
      lambda(Eigen::VectorXd::Zero(m)),
      tau_generalized(Eigen::VectorXd::Zero(nv)),
      h(Eigen::VectorXd::Zero(nv)) {
  check_size("support inverse dynamics data: contact set (model nv)", contacts.nv(), model.nv);
  work.P = Eigen::MatrixXd::Zero(nv, m);
  work.W = Eigen::MatrixXd::Zero(m, nv);
  work.A = Eigen::MatrixXd::Zero(nv, na);
  work.c = Eigen::VectorXd::Zero(nv);
  work.svd_A = Eigen::JacobiSVD<Eigen::MatrixXd>(nv, na, kThin);
  work.t = Eigen::VectorXd::Zero(na);
  work.Jb = Eigen::MatrixXd::Zero(nb, m);
  if (nb > 0 && m > 0) work.svd_b = Eigen::JacobiSVD<Eigen::MatrixXd>(nb, m, kThinUFullV);
  work.V = Eigen::MatrixXd::Identity(m, m);
  work.H = Eigen::MatrixXd::Zero(m, m);
  work.HV = Eigen::MatrixXd::Zero(m, m);
  work.llt_H = Eigen::LLT<Eigen::MatrixXd>(m);
  work.mu = Eigen::VectorXd::Zero(m);
  work.g = Eigen::VectorXd::Zero(m);
  work.s = Eigen::VectorXd::Zero(m);
  work.e = Eigen::VectorXd::Zero(nv);
}

const Eigen::VectorXd& support_inverse_dynamics(const Model& model, Data& data,
                                                const ContactSet& contacts, ContactData& cdata,
                                                SupportInverseDynamicsData& sid,
                                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                                const Eigen::Ref<const Eigen::VectorXd>& u,
                                                const Eigen::Ref<const Eigen::VectorXd>& du_des,
                                                const SupportInverseDynamicsOptions& options) {
  check_size("support inverse dynamics: contact set (model nv)", contacts.nv(), model.nv);
  check_size("support inverse dynamics data (nv)", sid.nv, model.nv);
  check_size("support inverse dynamics data (actuated)", sid.na,
             model.floating_base ? model.nv - 6 : model.nv);
  check_size("support inverse dynamics data (contact rows)", sid.m, contacts.dim());
  check_size("support inverse dynamics: contact data (rows)", cdata.m, contacts.dim());
  check_vector("support inverse dynamics: du_des", du_des, model.nv);
  check_options(options, sid);

  // h = M u̇* + b + g, J_c, J̇_c u and how far u̇* is from J_c u̇ + J̇_c u = 0
  compute_contact_kinematics(model, data, contacts, cdata, q, u);
  sid.h = rnea(model, data, q, u, du_des);
  if (sid.m > 0) {
    sid.work.s = cdata.dJ_c_u;
    sid.work.s.noalias() += cdata.J_c * du_des;
    sid.consistency = sid.work.s.lpNorm<Eigen::Infinity>();
  } else {
    sid.consistency = 0.0;
  }

  if (options.distribution == ForceDistribution::MinimumTorque)
    minimum_torque(model, data, contacts, cdata, sid, q, options);
  else base_rows_distribution(cdata, sid, options);

  // Sᵀ τ and the EoM residual h − Sᵀ τ − J_cᵀ λ
  sid.tau_generalized.head(sid.nb).setZero();
  sid.tau_generalized.tail(sid.na) = sid.tau;
  sid.work.e = sid.h - sid.tau_generalized;
  if (sid.m > 0) sid.work.e.noalias() -= cdata.J_c.transpose() * sid.lambda;
  sid.residual = sid.work.e.lpNorm<Eigen::Infinity>();
  return sid.tau;
}

}  // namespace rodyn
