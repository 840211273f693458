#pragma once
// The factors every rigid-contact solve starts from (contact/constrained_dynamics.cpp,
// wbc/support_inverse_dynamics.cpp):
//   M = Lᵀ D L (TreeFactorization),  G = J_c M⁻¹ J_cᵀ = Z Zᵀ,  G + μ I = L_G L_Gᵀ (Cholesky)

#include <string>

#include "rodyn/contact/contact_data.hpp"
#include "rodyn/model/data.hpp"

namespace rodyn {
namespace internal {

/// "F1 (point), F2 (surface)": the contacts, for error messages.
std::string contact_frame_list(const Model& model, const ContactSet& contacts);

/// Factors data.M and G + proximal · I into cdata (G, work.M_factor, work.Z, work.llt_G) and
/// sets cdata.factored. With proximal = 0, a G whose Cholesky pivot is rounding noise of the
/// others (dependent rows) is refused.
/// @throws SingularInertiaError "WHO: the mass matrix M(q) is not positive definite …",
///         SingularContactError "WHO: the contact operator … is singular for the contacts …;
///         REMEDY"
void factor_contact_operator(const Model& model, const Data& data, const ContactSet& contacts,
                             ContactData& cdata, double proximal, const char* who,
                             const char* remedy);

}  // namespace internal
}  // namespace rodyn
