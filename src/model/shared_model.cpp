// A Model shared by a simulator and its controllers (include/rodyn/model/shared_model.hpp).
#include "rodyn/model/shared_model.hpp"

#include <string>

#include "rodyn/core/error.hpp"

namespace rodyn {

const Model& checked_model(const SharedModel& model, const char* who) {
  if (!model) throw StateError(std::string(who) + ": no model (null SharedModel)");
  return *model;
}

}  // namespace rodyn
