#include "rodyn/contact/rigid_contact.hpp"

#include "rodyn/core/error.hpp"

namespace rodyn {

int contact_dim(ContactType type) { return type == ContactType::Point ? 3 : 6; }

const char* to_string(ContactType type) { return type == ContactType::Point ? "point" : "surface"; }

ContactSet::ContactSet(const Model& model, const std::vector<RigidContact>& contacts)
    : contacts_(contacts), nv_(model.nv) {
  for (const RigidContact& c : contacts_) {
    const int f = model.frame_id(c.frame);  // NameError naming the closest frames
    for (int g : frames_)
      if (g == f) throw DomainError("contact frame '" + c.frame + "' given twice");
    frames_.push_back(f);
    rows_.push_back(m_);
    m_ += contact_dim(c.type);
  }
}

namespace {
std::vector<RigidContact> with_type(const std::vector<std::string>& frames, ContactType type) {
  std::vector<RigidContact> out;
  for (const std::string& f : frames) out.push_back({f, type});
  return out;
}
}  // namespace

ContactSet::ContactSet(const Model& model, const std::vector<std::string>& frames, ContactType type)
    : ContactSet(model, with_type(frames, type)) {}

}  // namespace rodyn
