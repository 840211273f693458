// Defaults of the diagnostics interface (include/rodyn/control/controller.hpp): the
// names/values pair and the older (name, value) list are each built from the other.
//   diagnostics()        = zip(diagnostic_names(), diagnostic_values())          (1)
//   diagnostic_names()   = first  of each pair of diagnostics()                   (2)
//   diagnostic_values()  = second of each pair of diagnostics(), NaN past its end (3)
// A controller overriding neither side would recurse (1) → (2) → (1); the adapters (2), (3)
// mark the controller they are adapting, and (1) of that controller then yields nothing
// (a controller without diagnostics).
#include "rodyn/control/controller.hpp"

#include <limits>

namespace rodyn {

namespace {

// The controller whose legacy diagnostics() the adapters (2), (3) are calling on this thread.
thread_local const Controller* g_adapting = nullptr;

class AdaptingScope {
 public:
  explicit AdaptingScope(const Controller* c) : previous_(g_adapting) { g_adapting = c; }
  ~AdaptingScope() { g_adapting = previous_; }
  AdaptingScope(const AdaptingScope&) = delete;
  AdaptingScope& operator=(const AdaptingScope&) = delete;

 private:
  const Controller* previous_;
};

}  // namespace

void Controller::diagnostic_names(std::vector<std::string>& out) const {
  // (2)
  std::vector<Diagnostic> pairs;
  {
    const AdaptingScope scope(this);
    diagnostics(pairs);
  }
  for (Diagnostic& d : pairs) out.push_back(std::move(d.first));
}

void Controller::diagnostic_values(Eigen::Ref<Eigen::VectorXd> out) const {
  // (3)
  std::vector<Diagnostic> pairs;
  {
    const AdaptingScope scope(this);
    diagnostics(pairs);
  }
  for (Eigen::Index i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::size_t>(i) < pairs.size()
                 ? pairs[static_cast<std::size_t>(i)].second
                 : std::numeric_limits<double>::quiet_NaN();
}

void Controller::diagnostics(std::vector<Diagnostic>& out) const {
  if (g_adapting == this) return;  // neither side overridden: no diagnostics
  // (1)
  std::vector<std::string> names;
  diagnostic_names(names);
  if (names.empty()) return;
  Eigen::VectorXd values(static_cast<Eigen::Index>(names.size()));
  diagnostic_values(values);
  out.reserve(out.size() + names.size());
  for (std::size_t i = 0; i < names.size(); ++i)
    out.emplace_back(std::move(names[i]), values[static_cast<Eigen::Index>(i)]);
}

}  // namespace rodyn
