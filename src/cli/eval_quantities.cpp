// Dynamics quantities of `rodyn eval` (per sample): ID, M, b + g, g, FD, energies, CoM and the
// centroidal momentum matrix.
#include "cli/eval_quantities.hpp"

#include "cli/common.hpp"
#include "rodyn/contact/constrained_dynamics.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/dynamics/rnea_derivatives.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"

namespace rodyn {
namespace cli {

namespace {

// Centroidal momentum matrix A_G (6×nv), h_G = A_G u = [Σ m_i v_C,i; Σ (Θ_i ω_i + m_i (c_i − c) ×
// v_C,i)] (world axes, angular part about the CoM c), from the world-origin Jacobian columns
// J_k of data.J: the momentum of body i at the world origin is I_i^O J_i u with I_i^O its
// inertia at the world origin in world axes; shifting to c gives the angular rows
// h_ang,G = h_ang,O − c × h_lin. Also returns the CoM and total moving mass.
Matrix6X centroidal_momentum_matrix(const Model& model, const Data& data, Vector3& com,
                                    double& mass) {
  Matrix6X A_O = Matrix6X::Zero(6, model.nv);
  Vector3 h = Vector3::Zero();
  mass = 0.0;
  for (int i = 1; i < model.nbodies; ++i) {
    const SpatialInertia I_O = model.inertia[i].transformed(data.T_IB[i]);
    mass += I_O.mass();
    h += I_O.first_moment();
    int k = model.idx_v[i] + model.nv_joint[i] - 1;
    while (k >= 0) {
      A_O.col(k) += (I_O * Motion(data.J.col(k))).vector();
      k = model.dof_parent[k];
    }
  }
  com = mass > 0.0 ? Vector3(h / mass) : Vector3::Zero();
  Matrix6X A_G = A_O;
  for (int k = 0; k < model.nv; ++k)
    A_G.col(k).tail<3>() -= com.cross(Vector3(A_O.col(k).head<3>()));
  return A_G;
}

}  // namespace

void add_derivative_quantities(const Model& model, Data& data, const EvalInput& in,
                               nlohmann::json& out) {
  Eigen::MatrixXd dq, dv, aq, av, at;
  compute_rnea_derivatives(model, data, in.q, in.v, in.a, dq, dv);
  nlohmann::json d = {{"dtau_dq", to_json(dq)}, {"dtau_dv", to_json(dv)}};
  try {
    compute_aba_derivatives(model, data, in.q, in.v, in.tau, aq, av, at);
    d["ddq_dq"] = to_json(aq);
    d["ddq_dv"] = to_json(av);
    d["ddq_dtau"] = to_json(at);
  } catch (const SingularInertiaError& e) {  // as "ddq": null with the reason
    d["ddq_dq"] = d["ddq_dv"] = d["ddq_dtau"] = nullptr;
    d["ddq_error"] = e.what();
  }
  out["derivatives"] = std::move(d);
}

void add_dynamics_quantities(const Model& model, Data& data, const EvalInput& in,
                             nlohmann::json& out) {
  compute_joint_jacobians(model, data, in.q);
  Vector3 com;
  double mass = 0.0;
  const Matrix6X Ag = centroidal_momentum_matrix(model, data, com, mass);
  // V = −Σ m_i I_gᵀ c_i over the moving bodies
  const double potential = -mass * model.gravity.dot(com);

  out["tau"] = to_json_vector(rnea(model, data, in.q, in.v, in.a));
  const Eigen::MatrixXd M = crba(model, data, in.q);
  out["M"] = to_json(M);
  out["nle"] = to_json_vector(nonlinear_effects(model, data, in.q, in.v));
  out["g"] = to_json_vector(generalized_gravity(model, data, in.q));
  try {
    out["ddq"] = to_json_vector(aba(model, data, in.q, in.v, in.tau));
  } catch (const SingularInertiaError& e) {
    // M(q) not positive definite (a massless chain, a negative moment): no acceleration
    // exists; the other quantities are still valid (docs/model.md)
    out["ddq"] = nullptr;
    out["ddq_error"] = e.what();
  }
  out["kinetic_energy"] = 0.5 * in.v.dot(M * in.v);
  out["potential_energy"] = potential;
  out["com"] = to_json_vector(com);
  out["Ag"] = to_json(Ag);
}

namespace {

// Stacked per-contact values in J_c's axes → one list per contact, world axes (a surface
// contact's rows [F; T] are in its frame's axes, C_IF turns both to the world).
nlohmann::json per_contact_world(const Model& model, const Data& data, const ContactSet& contacts,
                                 const Eigen::VectorXd& x) {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < contacts.size(); ++k) {
    Eigen::VectorXd f = x.segment(contacts.row(k), contacts.dim(k));
    if (contacts.contact(k).type == ContactType::Surface) {
      const Matrix3 C = frame_placement(model, data, contacts.frame(k)).C;
      f.head<3>() = C * f.head<3>();
      f.tail<3>() = C * f.tail<3>();
    }
    out.push_back(to_json_vector(f));
  }
  return out;
}

}  // namespace

void add_contact_quantities(const Model& model, Data& data, const ContactSet& contacts,
                            ContactData& cdata, const EvalInput& in, nlohmann::json& out) {
  constrained_forward_dynamics(model, data, contacts, cdata, in.q, in.v, in.tau);
  forward_kinematics(model, data, in.q);
  Eigen::VectorXd residual = cdata.dJ_c_u;
  residual.noalias() += cdata.J_c * cdata.du;
  out["contact"] = {{"ddq", to_json_vector(cdata.du)},
                    {"lambda", per_contact_world(model, data, contacts, cdata.lambda)},
                    {"residual", to_json_vector(residual)}};
  impulse_dynamics(model, data, contacts, cdata, in.q, in.v);
  out["impulse"] = {{"v_plus", to_json_vector(cdata.u_plus)},
                    {"impulse", per_contact_world(model, data, contacts, cdata.impulse)}};
}

}  // namespace cli
}  // namespace rodyn
