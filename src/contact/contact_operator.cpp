// The contact operator's factors (src/contact/internal/contact_operator.hpp).
#include "contact/internal/contact_operator.hpp"

#include "rodyn/core/error.hpp"

namespace rodyn {
namespace internal {

std::string contact_frame_list(const Model& model, const ContactSet& contacts) {
  std::string s;
  for (int k = 0; k < contacts.size(); ++k)
    s += (k ? ", " : "") + model.frames[contacts.frame(k)].name + " (" +
         to_string(contacts.contact(k).type) + ")";
  return s;
}

void factor_contact_operator(const Model& model, const Data& data, const ContactSet& contacts,
                             ContactData& cdata, double proximal, const char* who,
                             const char* remedy) {
  ContactData::Workspace& w = cdata.work;
  cdata.factored = false;
  if (!w.M_factor.compute(data.M)) {
    const int k = w.M_factor.singular_coordinate();
    const std::string joint = model.joint_name[model.dof_body[k]];
    throw SingularInertiaError(std::string(who) +
                                   ": the mass matrix M(q) is not positive definite (pivot of "
                                   "coordinate " +
                                   std::to_string(k) + ", joint '" + joint + "')",
                               joint);
  }
  w.M_factor.delassus(cdata.J_c, w.Z, cdata.G);
  if (cdata.m == 0) {
    cdata.factored = true;
    return;
  }
  const double scale = cdata.G.diagonal().maxCoeff();
  w.llt_G.compute(cdata.G + proximal * Eigen::MatrixXd::Identity(cdata.m, cdata.m));
  bool ok = w.llt_G.info() == Eigen::Success && scale > 0.0;
  if (ok && proximal == 0.0) {
    // a pivot that is rounding noise of the others: the rows are (numerically) dependent
    const double pivot = w.llt_G.matrixLLT().diagonal().cwiseAbs2().minCoeff();
    ok = pivot > 1e-10 * scale;
  }
  if (!ok)
    throw SingularContactError(std::string(who) + ": the contact operator J_c M⁻¹ J_cᵀ (" +
                               std::to_string(cdata.m) + "×" + std::to_string(cdata.m) +
                               ") is singular for the contacts " +
                               contact_frame_list(model, contacts) +
                               ": they are redundant or degenerate; " + remedy);
  cdata.factored = true;
}

}  // namespace internal
}  // namespace rodyn
