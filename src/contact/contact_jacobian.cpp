// Contact kinematics (include/rodyn/contact/contact_jacobian.hpp).
//   point k:    rows = I_J_C (linear rows of the world-axes frame Jacobian at C)
//   surface k:  rows = F_J_F (the body-axes frame Jacobian)
//   J̇_c u:      point: classical acceleration of C at u̇ = 0; surface: F_ẇ_F at u̇ = 0
#include "rodyn/contact/contact_jacobian.hpp"

#include <Eigen/SVD>

#include "rodyn/core/check.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"

namespace rodyn {

namespace {

void check_sizes(const Model& model, const ContactSet& contacts, const ContactData& cdata) {
  check_size("contact set (model nv)", contacts.nv(), model.nv);
  check_size("contact data (nv)", cdata.nv, model.nv);
  check_size("contact data (rows)", cdata.m, contacts.dim());
}

ReferenceFrame axes(ContactType type) {
  return type == ContactType::Point ? ReferenceFrame::World : ReferenceFrame::Body;
}

}  // namespace

const Eigen::MatrixXd& contact_jacobian(const Model& model, const Data& data,
                                        const ContactSet& contacts, ContactData& cdata) {
  check_sizes(model, contacts, cdata);
  for (int k = 0; k < contacts.size(); ++k) {
    const ContactType type = contacts.contact(k).type;
    frame_jacobian(model, data, contacts.frame(k), axes(type), cdata.work.J6);
    const int d = contacts.dim(k);
    cdata.J_c.middleRows(contacts.row(k), d) = cdata.work.J6.topRows(d);
  }
  return cdata.J_c;
}

const Eigen::VectorXd& contact_jacobian_rate_times_u(const Model& model, const Data& data,
                                                     const ContactSet& contacts,
                                                     ContactData& cdata) {
  check_sizes(model, contacts, cdata);
  for (int k = 0; k < contacts.size(); ++k) {
    const ContactType type = contacts.contact(k).type;
    const Vector6 a = frame_jacobian_rate_times_u(model, data, contacts.frame(k), axes(type));
    const int d = contacts.dim(k);
    cdata.dJ_c_u.segment(contacts.row(k), d) = a.head(d);
  }
  return cdata.dJ_c_u;
}

void compute_contact_kinematics(const Model& model, Data& data, const ContactSet& contacts,
                                ContactData& cdata, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& u) {
  forward_kinematics(model, data, q, u);
  update_joint_jacobians(model, data);
  contact_jacobian(model, data, contacts, cdata);
  contact_jacobian_rate_times_u(model, data, contacts, cdata);
}

void set_contact_references(const Model& model, const Data& data, const ContactSet& contacts,
                            ContactData& cdata) {
  check_sizes(model, contacts, cdata);
  for (int k = 0; k < contacts.size(); ++k)
    cdata.T_ref[k] = frame_placement(model, data, contacts.frame(k));
  cdata.has_references = true;
}

namespace {

int rank_of(const Eigen::Ref<const Eigen::MatrixXd>& A, double tolerance) {
  if (A.size() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  const Eigen::VectorXd& s = svd.singularValues();
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s[i] > tolerance * s[0]) ++r;
  return s[0] > 0.0 ? r : 0;
}

}  // namespace

ContactRank contact_rank(const Model& model, const Eigen::Ref<const Eigen::MatrixXd>& J_c,
                         double tolerance) {
  check_size("J_c (columns)", J_c.cols(), model.nv);
  check_finite("J_c", J_c);
  check_nonnegative("contact_rank: tolerance", tolerance);
  const int nb = model.floating_base ? 6 : 0;
  ContactRank r;
  r.constraints = rank_of(J_c, tolerance);
  r.base = rank_of(J_c.leftCols(nb), tolerance);
  r.joints = r.constraints - r.base;
  r.redundant = static_cast<int>(J_c.rows()) - r.constraints;
  r.free = model.nv - r.constraints;
  return r;
}

Eigen::MatrixXd contact_null_space(const Eigen::Ref<const Eigen::MatrixXd>& J_c, double tolerance) {
  check_finite("J_c", J_c);
  check_nonnegative("contact_null_space: tolerance", tolerance);
  const Eigen::Index n = J_c.cols();
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
  if (J_c.rows() == 0) return N;
  // J_c⁺ J_c = V_r V_rᵀ over the singular vectors of the non-zero singular values
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_c, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s[i] > tolerance * s[0]) N -= svd.matrixV().col(i) * svd.matrixV().col(i).transpose();
  return N;
}

}  // namespace rodyn
