// The simulated robot (include/rodyn/sim/plant.hpp).
//   τ_p = joint passive forces (dynamics/passive_forces) + Σ_c J_P,cᵀ I_F_c (contact/)   (1)
//   u̇ = ABA(q, u, τ + τ_p)                                                              (2)
//   implicit Euler: (M − hD − h²K) Δu = h (τ + τ_p − b − g + h K u)                      (3)
//   variational: f = τ + τ_p − g + C(q,u)ᵀ u, where ½ uᵀ(∂M/∂q_k)u = (Cᵀu)_k for the
//   Christoffel-consistent C of coriolis_matrix, so that −∂H/∂q(q, M u) = Cᵀu − g        (4)
// Ref: [Echeandia & Wensing 2021] for C; tests/sim/variational_test.cpp checks (4) against
// central differences of ℒ = T − U_g.
#include "rodyn/sim/plant.hpp"

#include "rodyn/core/check.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/coriolis.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/kinematics/frames.hpp"

namespace rodyn {

RobotPlant::RobotPlant(SharedModel model, const Environment& environment,
                       JointPassiveForces passive)
    : shared_model_(std::move(model)),
      model_(checked_model(shared_model_, "RobotPlant")),
      data_(model_),
      passive_(std::move(passive)),
      contact_(model_, environment) {
  const int nv = model_.nv;
  if (passive_.limit_stiffness.size() == 0) passive_.limit_stiffness = Eigen::VectorXd::Zero(nv);
  if (passive_.limit_damping.size() == 0) passive_.limit_damping = Eigen::VectorXd::Zero(nv);
  set_limit_springs(passive_.limit_stiffness, passive_.limit_damping);
  contact_state_ = contact_.initial_state();
  tau_ = Eigen::VectorXd::Zero(nv);
  tau_p_ = Eigen::VectorXd::Zero(nv);
  tau_total_ = Eigen::VectorXd::Zero(nv);
  K_ = Eigen::MatrixXd::Zero(nv, nv);
  D_ = Eigen::MatrixXd::Zero(nv, nv);
}

void RobotPlant::set_limit_springs(const Eigen::VectorXd& stiffness,
                                   const Eigen::VectorXd& damping) {
  check_size("limit stiffness", stiffness.size(), model_.nv);
  check_size("limit damping", damping.size(), model_.nv);
  passive_.limit_stiffness = stiffness;
  passive_.limit_damping = damping;
}

void RobotPlant::passive_forces(const Eigen::VectorXd& q, const Eigen::VectorXd& u, bool jacobians,
                                bool advance) {
  // (1)
  tau_p_.setZero();
  if (jacobians) {
    K_.setZero();
    D_.setZero();
  }
  add_joint_passive_forces(model_, passive_, q, u, tau_p_, jacobians ? &K_ : nullptr,
                           jacobians ? &D_ : nullptr);
  contact_.evaluate(model_, data_, q, u, contact_state_, advance, tau_p_, jacobians ? &K_ : nullptr,
                    jacobians ? &D_ : nullptr);
}

void RobotPlant::observe(const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  passive_forces(q, u, false, true);
}

Vector6 RobotPlant::contact_wrench() {
  if (contact_.empty()) return Vector6::Zero();
  Vector3 I_r_IS = Vector3::Zero();
  if (contact_.sensor_frame() >= 0) {  // data_ holds the placements of the last evaluation
    const Frame& f = model_.frames[contact_.sensor_frame()];
    I_r_IS = point_position(model_, data_, f.body, f.T_BF.r);
  }
  return contact_.wrench(I_r_IS);
}

double RobotPlant::energy(const Eigen::VectorXd& q, const Eigen::VectorXd& u) {
  return mechanical_energy(model_, data_, q, u) + contact_.potential_energy(contact_state_) +
         limit_spring_energy(model_, passive_, q);
}

void RobotPlant::acceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                              Eigen::VectorXd& du) {
  // (2)
  passive_forces(q, u, false, false);
  tau_total_ = tau_ + tau_p_;
  du = aba(model_, data_, q, u, tau_total_);
}

void RobotPlant::implicit_system(const Eigen::VectorXd& q, const Eigen::VectorXd& u, double h,
                                 Eigen::MatrixXd& A, Eigen::VectorXd& r) {
  // (3)
  passive_forces(q, u, true, false);
  A = crba(model_, data_, q);
  A.noalias() -= h * D_;
  A.noalias() -= (h * h) * K_;
  const Eigen::VectorXd& nle = nonlinear_effects(model_, data_, q, u);
  r = tau_ + tau_p_ - nle;
  r.noalias() += h * (K_ * u);
  r *= h;
}

void RobotPlant::mass_matrix(const Eigen::VectorXd& q, Eigen::MatrixXd& M) {
  M = crba(model_, data_, q);
}

void RobotPlant::variational_force(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                   Eigen::VectorXd& f, Eigen::MatrixXd* D) {
  // (4), with the passive forces at (q, u) (D on request)
  passive_forces(q, u, D != nullptr, false);
  if (D != nullptr) *D = D_;
  f = tau_ + tau_p_;
  const Eigen::MatrixXd& C = coriolis_matrix(model_, data_, q, u);
  f.noalias() += C.transpose() * u;
  f -= generalized_gravity(model_, data_, q);
}

}  // namespace rodyn
