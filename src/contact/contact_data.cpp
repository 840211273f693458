#include "rodyn/contact/contact_data.hpp"

namespace rodyn {

ContactData::ContactData(const Model& model, const ContactSet& contacts)
    : nv(model.nv),
      m(contacts.dim()),
      J_c(Eigen::MatrixXd::Zero(m, nv)),
      dJ_c_u(Eigen::VectorXd::Zero(m)),
      G(Eigen::MatrixXd::Zero(m, m)),
      du(Eigen::VectorXd::Zero(nv)),
      lambda(Eigen::VectorXd::Zero(m)),
      a_des(Eigen::VectorXd::Zero(m)),
      u_plus(Eigen::VectorXd::Zero(nv)),
      impulse(Eigen::VectorXd::Zero(m)),
      T_ref(contacts.size()) {
  work.M_factor = TreeFactorization(model);
  work.llt_G = Eigen::LLT<Eigen::MatrixXd>(m);
  work.Z = Eigen::MatrixXd::Zero(m, nv);
  work.r = Eigen::VectorXd::Zero(m);
  work.w = Eigen::VectorXd::Zero(nv);
  work.s = Eigen::VectorXd::Zero(m);
  work.J6 = Matrix6X::Zero(6, nv);
}

}  // namespace rodyn
