// Parses a robot scenario with the installed rodyn::io (yaml-cpp behind it) and checks a field.
#include <cstdio>
#include <rodyn/io.hpp>  // self-contained when installed

int main() {
  using namespace rodyn;
  const ConfigNode root =
      parse_yaml("duration: 2.5\ncontroller: {type: pd, kp: 10}\n", "inline.yaml");
  const double T = root.at("duration").as_double();
  const std::string type = root.at("controller").at("type").as_string();
  std::printf("duration %.3g s, controller %s, %zu controller types registered\n", T, type.c_str(),
              controller_types().size());
  return T == 2.5 && type == "pd" && has_controller_type("pd") ? 0 : 1;
}
