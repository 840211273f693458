// Energies of the tree, body by body.
//   T = Σᵢ ½ vᵢᵀ Iᵢ vᵢ + ½ uᵀ diag(a) u   (1)  vᵢ, Iᵢ in body axes at the body origin; a armature
//   U_g = −Σᵢ mᵢ I_gᵀ (I_r_IBᵢ + C_IBᵢ cᵢ)   (2)  cᵢ = B_r_BC of body i
// Ref: [RD: 3.2], [RBDA 2.13].
#include "rodyn/dynamics/energy.hpp"

#include "rodyn/kinematics/forward_kinematics.hpp"

namespace rodyn {

double kinetic_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& u) {
  forward_kinematics(model, data, q, u);
  // (1)
  double T = 0.0;
  for (int i = 1; i < model.nbodies; ++i) T += model.inertia[i].kinetic_energy(data.v[i]);
  return T + 0.5 * u.dot(model.armature.cwiseProduct(u));  // + ½ uᵀ diag(a) u
}

double potential_energy(const Model& model, Data& data,
                        const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  return potential_energy(model, data);
}

double potential_energy(const Model& model, const Data& data) {
  // (2)
  double U = 0.0;
  for (int i = 1; i < model.nbodies; ++i) {
    const SpatialInertia& I = model.inertia[i];
    const Transform& T_IB = data.T_IB[i];
    // m I_r_IC = m I_r_IB + C_IB h
    U -= model.gravity.dot(I.mass() * T_IB.r + T_IB.C * I.first_moment());
  }
  return U;
}

double potential_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const std::vector<Spring>& springs) {
  const double U_s = spring_potential_energy(model, data, q, springs);
  return U_s + potential_energy(model, data, q);
}

double mechanical_energy(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& u) {
  const double T = kinetic_energy(model, data, q, u);
  return T + potential_energy(model, data);
}

}  // namespace rodyn
