// Support-consistent dynamics and impacts (include/rodyn/contact/constrained_dynamics.hpp).
//   M = Lᵀ D L (branch-sparse), M⁻¹ = Bᵀ B,  Z = J_c Bᵀ,  G = Z Zᵀ = J_c M⁻¹ J_cᵀ     (1)
//   dynamics:  w = M⁻¹ (τ − b − g),  r = J_c w + J̇_c u − a*,  G λ = −r,
//              u̇ = w + Bᵀ Zᵀ λ                                                     (2)
//   impact:    r = (1 + e) J_c u⁻,  G Λ = −r,  u⁺ = u⁻ + Bᵀ Zᵀ Λ,
//              KE⁻ − KE⁺ = ½ (1 − e²) ṙ⁻ᵀ Λ_c ṙ⁻ = −½ (1 − e) ṙ⁻ᵀ Λ                  (3)
//   G λ = −r directly (one Cholesky) or by the proximal point iteration
//              (G + μ I) λ_{k+1} = μ λ_k − r                                          (4)
#include "rodyn/contact/constrained_dynamics.hpp"

#include <cmath>

#include "contact/internal/contact_operator.hpp"
#include "rodyn/contact/contact_jacobian.hpp"
#include "rodyn/core/check.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/rotation_vector.hpp"

namespace rodyn {

namespace {

constexpr const char* kProximalRemedy = "solve with a proximal regularisation (proximal > 0)";

// check_nonnegative without building its std::string argument (the hot path allocates nothing)
void require_nonnegative(const char* what, double x) {
  if (!(x >= 0.0 && std::isfinite(x))) check_nonnegative(what, x);
}

void check_options(const ContactSolveOptions& o) {
  require_nonnegative("contact solve: proximal", o.proximal);
  if (o.max_iterations < 1)
    throw DomainError("contact solve: max_iterations must be >= 1, got " +
                      std::to_string(o.max_iterations));
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    throw DomainError("contact solve: tolerance must be a finite value > 0, got " +
                      format_number(o.tolerance));
}

// (4): solves G x = −r into x (cdata.work.r holds r); returns the iteration count.
int solve_delassus(ContactData& cdata, const ContactSolveOptions& o, Eigen::VectorXd& x) {
  ContactData::Workspace& w = cdata.work;
  if (cdata.m == 0) return 0;
  if (o.proximal == 0.0) {
    x = -w.r;
    w.llt_G.solveInPlace(x);
    return 1;
  }
  const double r_max = std::max(1.0, w.r.lpNorm<Eigen::Infinity>());
  x.setZero();
  int it = 0;
  while (it < o.max_iterations) {
    x = o.proximal * x - w.r;
    w.llt_G.solveInPlace(x);
    ++it;
    w.s = w.r;
    w.s.noalias() += cdata.G * x;
    if (w.s.lpNorm<Eigen::Infinity>() <= o.tolerance * r_max) break;
  }
  return it;
}

// Baumgarte target a* = −K_d J_c u − K_p e into cdata.a_des.
void baumgarte_target(const Model& model, const Data& data, const ContactSet& contacts,
                      ContactData& cdata, const Eigen::Ref<const Eigen::VectorXd>& u,
                      const ConstrainedDynamicsOptions& o) {
  require_nonnegative("constrained dynamics: baumgarte_kp", o.baumgarte_kp);
  require_nonnegative("constrained dynamics: baumgarte_kd", o.baumgarte_kd);
  cdata.a_des.setZero();
  if (o.baumgarte_kd > 0.0) cdata.a_des.noalias() = -o.baumgarte_kd * (cdata.J_c * u);
  if (o.baumgarte_kp == 0.0) return;
  if (!cdata.has_references)
    throw DomainError(
        "constrained dynamics: baumgarte_kp > 0 needs the held placements "
        "(set_contact_references)");
  for (int k = 0; k < contacts.size(); ++k) {
    const Transform T = frame_placement(model, data, contacts.frame(k));
    const Transform& R = cdata.T_ref[k];
    const int row = contacts.row(k);
    if (contacts.contact(k).type == ContactType::Point) {
      cdata.a_des.segment<3>(row) -= o.baumgarte_kp * (T.r - R.r);
    } else {
      cdata.a_des.segment<3>(row) -= o.baumgarte_kp * (T.C.transpose() * (T.r - R.r));
      cdata.a_des.segment<3>(row + 3) -= o.baumgarte_kp * log_so3(R.C.transpose() * T.C);
    }
  }
}

void check_data(const Model& model, const ContactSet& contacts, const ContactData& cdata) {
  check_size("contact set (model nv)", contacts.nv(), model.nv);
  check_size("contact data (nv)", cdata.nv, model.nv);
  check_size("contact data (rows)", cdata.m, contacts.dim());
}

// (2) from data.M, data.nle, cdata.J_c, dJ_c_u, a_des
const Eigen::VectorXd& solve_stage(const Model& model, const Data& data, const ContactSet& contacts,
                                   ContactData& cdata, const Eigen::Ref<const Eigen::VectorXd>& tau,
                                   const ContactSolveOptions& options) {
  internal::factor_contact_operator(model, data, contacts, cdata, options.proximal,
                                    "contact dynamics", kProximalRemedy);
  ContactData::Workspace& w = cdata.work;
  w.w = tau - data.nle;
  w.M_factor.solve_in_place(w.w);
  w.r = cdata.dJ_c_u - cdata.a_des;
  w.r.noalias() += cdata.J_c * w.w;
  cdata.iterations = solve_delassus(cdata, options, cdata.lambda);
  cdata.du.noalias() = w.Z.transpose() * cdata.lambda;
  w.M_factor.apply_Bt(cdata.du);
  cdata.du += w.w;
  w.s = cdata.dJ_c_u - cdata.a_des;
  w.s.noalias() += cdata.J_c * cdata.du;
  cdata.residual = cdata.m ? w.s.lpNorm<Eigen::Infinity>() : 0.0;
  return cdata.du;
}


}  // namespace

const Eigen::VectorXd& constrained_forward_dynamics(const Model& model, Data& data,
                                                    const ContactSet& contacts, ContactData& cdata,
                                                    const Eigen::Ref<const Eigen::VectorXd>& q,
                                                    const Eigen::Ref<const Eigen::VectorXd>& u,
                                                    const Eigen::Ref<const Eigen::VectorXd>& tau,
                                                    const ConstrainedDynamicsOptions& options) {
  check_data(model, contacts, cdata);
  check_options(options.solve);
  check_vector("constrained dynamics: tau", tau, model.nv);
  compute_contact_kinematics(model, data, contacts, cdata, q, u);
  baumgarte_target(model, data, contacts, cdata, u, options);
  crba(model, data, q);
  nonlinear_effects(model, data, q, u);
  return solve_stage(model, data, contacts, cdata, tau, options.solve);
}

const Eigen::VectorXd& solve_constrained_dynamics(const Model& model, const Data& data,
                                                  const ContactSet& contacts, ContactData& cdata,
                                                  const Eigen::Ref<const Eigen::VectorXd>& tau,
                                                  const ContactSolveOptions& options) {
  check_data(model, contacts, cdata);
  check_options(options);
  check_vector("constrained dynamics: tau", tau, model.nv);
  check_size("constrained dynamics: data.M", data.M.rows(), model.nv);
  check_size("constrained dynamics: data.nle", data.nle.size(), model.nv);
  return solve_stage(model, data, contacts, cdata, tau, options);
}


const Eigen::VectorXd& impulse_dynamics(const Model& model, Data& data, const ContactSet& contacts,
                                        ContactData& cdata,
                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& u_minus,
                                        const ImpulseOptions& options) {
  check_data(model, contacts, cdata);
  check_options(options.solve);
  const double e = options.restitution;
  if (!(e >= 0.0 && e <= 1.0))
    throw DomainError("impulse dynamics: restitution must be in [0, 1], got " + format_number(e));
  check_vector("impulse dynamics: u_minus", u_minus, model.nv);
  compute_joint_jacobians(model, data, q);
  contact_jacobian(model, data, contacts, cdata);
  crba(model, data, q);
  internal::factor_contact_operator(model, data, contacts, cdata, options.solve.proximal,
                                    "impulse dynamics", kProximalRemedy);
  // (3)
  ContactData::Workspace& w = cdata.work;
  w.r.noalias() = (1.0 + e) * (cdata.J_c * u_minus);
  cdata.iterations = solve_delassus(cdata, options.solve, cdata.impulse);
  cdata.u_plus.noalias() = w.Z.transpose() * cdata.impulse;
  w.M_factor.apply_Bt(cdata.u_plus);
  cdata.u_plus += u_minus;
  cdata.energy_loss = cdata.m ? -0.5 * (1.0 - e) / (1.0 + e) * w.r.dot(cdata.impulse) : 0.0;
  w.s.noalias() = cdata.J_c * cdata.u_plus;
  w.s += e * (w.r / (1.0 + e));
  cdata.residual = cdata.m ? w.s.lpNorm<Eigen::Infinity>() : 0.0;
  return cdata.u_plus;
}

Eigen::MatrixXd contact_inertia(const ContactData& cdata) {
  if (!cdata.factored)
    throw StateError("contact_inertia: no constrained_forward_dynamics or impulse_dynamics yet");
  if (cdata.m == 0) return Eigen::MatrixXd(0, 0);
  Eigen::LLT<Eigen::MatrixXd> llt(cdata.G);
  const double scale = cdata.G.diagonal().maxCoeff();
  if (llt.info() != Eigen::Success ||
      !(llt.matrixLLT().diagonal().cwiseAbs2().minCoeff() > 1e-10 * scale))
    throw SingularContactError(
        "contact_inertia: J_c M⁻¹ J_cᵀ is singular (redundant contacts): Λ_c does not exist");
  return llt.solve(Eigen::MatrixXd::Identity(cdata.m, cdata.m));
}

Eigen::MatrixXd dynamically_consistent_projector(const ContactData& cdata) {
  const Eigen::MatrixXd Lambda = contact_inertia(cdata);
  // M⁻¹ J_cᵀ = Bᵀ Zᵀ
  Eigen::MatrixXd Minv_JT = cdata.work.Z.transpose();
  for (Eigen::Index c = 0; c < Minv_JT.cols(); ++c) cdata.work.M_factor.apply_Bt(Minv_JT.col(c));
  return Eigen::MatrixXd::Identity(cdata.nv, cdata.nv) - Minv_JT * Lambda * cdata.J_c;
}

}  // namespace rodyn
