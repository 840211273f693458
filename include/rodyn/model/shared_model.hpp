#pragma once
/// One Model shared, read-only, by everything that runs on it: a simulator and every
/// controller of a run read the same Model — one gravity, one set of inertias — and keep it
/// alive. A caller who hands a plain `const Model&` gets a private copy instead.

#include <memory>

#include "rodyn/model/model.hpp"

namespace rodyn {

using SharedModel = std::shared_ptr<const Model>;

/// A shared copy of `model`.
inline SharedModel share(const Model& model) { return std::make_shared<const Model>(model); }

/// The model behind `model`. @throws StateError "WHO: no model (null SharedModel)"
const Model& checked_model(const SharedModel& model, const char* who);

}  // namespace rodyn
