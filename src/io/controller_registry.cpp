#include "rodyn/io/controller_registry.hpp"

#include <map>
#include <mutex>

#include "rodyn/core/error.hpp"
#include "io/internal/standard_controllers.hpp"

namespace rodyn {

namespace {

struct Entry {
  ControllerFactory factory;
  std::string description;
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, Entry> entries;
  bool builtins = false;
};

Registry& registry() {
  static Registry r;
  return r;
}

// Registers the standard types once (outside the lock: they call register_controller_type).
void ensure_builtins() {
  static std::once_flag once;
  std::call_once(once, [] { internal::register_standard_controllers(); });
}

}  // namespace

void register_controller_type(const std::string& name, ControllerFactory factory,
                              const std::string& description) {
  if (name.empty()) throw NameError("register_controller_type: empty name");
  if (!factory) throw NameError("register_controller_type('" + name + "'): empty factory");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.entries[name] = Entry{std::move(factory), description};
}

bool has_controller_type(const std::string& name) {
  ensure_builtins();
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.entries.count(name) > 0;
}

std::vector<std::pair<std::string, std::string>> controller_types() {
  ensure_builtins();
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& kv : r.entries) out.emplace_back(kv.first, kv.second.description);
  return out;
}

std::unique_ptr<Controller> make_controller(const std::string& name, const SharedModel& model,
                                            const ConfigNode& controller,
                                            const ConfigNode& reference) {
  ensure_builtins();
  ControllerFactory factory;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.entries.find(name);
    if (it == r.entries.end()) {
      std::string list;
      for (const auto& kv : r.entries) list += (list.empty() ? "" : ", ") + kv.first;
      throw NameError("unknown controller type '" + name + "' (known: " + list + ")");
    }
    factory = it->second.factory;
  }
  std::unique_ptr<Controller> c = factory(model, controller, reference);
  if (!c) throw NameError("controller type '" + name + "': the factory returned nothing");
  return c;
}

}  // namespace rodyn
