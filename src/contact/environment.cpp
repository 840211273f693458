#include "rodyn/contact/environment.hpp"

#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"

namespace rodyn {

const char* to_string(FrictionModel model) {
  switch (model) {
    case FrictionModel::None: return "none";
    case FrictionModel::Regularized: return "regularized";
    case FrictionModel::StickSlip: return "stick_slip";
  }
  return "?";
}

FrictionModel parse_friction_model(const std::string& name) {
  if (name == "none") return FrictionModel::None;
  if (name == "regularized") return FrictionModel::Regularized;
  if (name == "stick_slip") return FrictionModel::StickSlip;
  throw NameError("unknown friction model '" + name + "' (known: none, regularized, stick_slip)");
}

ContactSite resolve_contact_site(const Model& model, const std::string& name,
                                 const std::string& frame, const std::string& body,
                                 const Vector3& offset, const char* what) {
  ContactSite s;
  if (!frame.empty()) {
    const Frame& f = model.frames[model.frame_id(frame)];
    s.body = f.body;
    s.B_r_BS = f.T_BF.act(offset);
    s.name = name.empty() ? frame : name;
  } else if (!body.empty()) {
    s.body = model.body_id(body);
    s.B_r_BS = offset;
    s.name = name.empty() ? body : name;
  } else {
    throw NameError(std::string(what) + " '" + name + "': give a frame or a body");
  }
  if (!offset.allFinite())
    throw DomainError(std::string(what) + " '" + s.name + "': offset not finite");
  return s;
}

void normalize_plane(ContactPlane& p) {
  const std::string w = "plane '" + p.name + "'";
  if (!p.I_r_IO.allFinite()) throw DomainError(w + ": point is not finite");
  const double nn = p.I_n.norm();
  if (!(nn > 1e-12) || !std::isfinite(nn)) throw DomainError(w + ": normal must be non-zero");
  p.I_n /= nn;
  check_nonnegative(w + ": mu", p.mu);
}

// Outside: the nearest point c = clamp(p, −h, h), d = ‖p − c‖, n = (p − c)/d. Inside (or on
// the surface): the face of largest |p_k| − h_k, d = that value, n = sign(p_k) e_k.
double box_signed_distance(const Vector3& p, const Vector3& h, Vector3& n) {
  const Vector3 q = p.cwiseAbs() - h;
  const Vector3 outside = q.cwiseMax(0.0);
  const double d = outside.norm();
  if (d > 0.0) {
    const Vector3 c = p.cwiseMax(-h).cwiseMin(h);
    n = (p - c) / d;
    return d;
  }
  Eigen::Index k = 0;
  const double inside = q.maxCoeff(&k);
  n = Vector3::Zero();
  n[k] = p[k] < 0.0 ? -1.0 : 1.0;
  return inside;
}

}  // namespace rodyn
