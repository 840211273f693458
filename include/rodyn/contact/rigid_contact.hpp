#pragma once
/// Rigid (bilateral) contacts on frames: the robot's points and soles that the environment
/// holds still, and the stacked contact Jacobian J_c of the course.
///   point contact (3-D):    I_v_C = I_J_C u = 0        (the frame origin C does not move)
///   surface contact (6-D):  F_w_F = F_J_F u = 0        (the frame F does not move)
/// Ref: [RD: contact kinematics, support-consistent dynamics].

#include <string>
#include <vector>

#include "rodyn/math/types.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Point: 3 rows, world axes, at the frame origin (a foot). Surface: 6 rows [linear; angular]
/// of the frame's twist in its own axes (a sole; its wrench is [F; T] at the frame origin).
enum class ContactType { Point, Surface };

/// 3 for Point, 6 for Surface.
int contact_dim(ContactType type);
/// "point" / "surface".
const char* to_string(ContactType type);

/// A rigid contact held by frame `frame`.
struct RigidContact {
  std::string frame;
  ContactType type = ContactType::Point;
};

/// The contacts of one support phase, resolved against a model: for contact k its frame
/// index, its rows [row(k), row(k) + dim(k)) in the stacked J_c, and the stacked size m.
/// Immutable once built; one ContactSet serves any number of ContactData.
class ContactSet {
 public:
  ContactSet() = default;
  /// @throws NameError (unknown frame), DomainError (the same frame twice)
  ContactSet(const Model& model, const std::vector<RigidContact>& contacts);
  /// All frames with one type: ContactSet(model, {"LF_FOOT", "RF_FOOT"}, ContactType::Point).
  ContactSet(const Model& model, const std::vector<std::string>& frames, ContactType type);

  int size() const { return static_cast<int>(contacts_.size()); }
  bool empty() const { return contacts_.empty(); }
  int dim() const { return m_; }  ///< m = Σ dim(k), rows of J_c
  const RigidContact& contact(int k) const { return contacts_[k]; }
  int frame(int k) const { return frames_[k]; }
  int row(int k) const { return rows_[k]; }
  int dim(int k) const { return contact_dim(contacts_[k].type); }
  int nv() const { return nv_; }  ///< velocity size of the model it was resolved against

 private:
  std::vector<RigidContact> contacts_;
  std::vector<int> frames_, rows_;
  int m_ = 0, nv_ = 0;
};

}  // namespace rodyn
