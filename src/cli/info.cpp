// `rodyn info MODEL.urdf [--floating-base] [--json] [--strict] [--package-path DIR...]`
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "rodyn/core/format.hpp"

namespace rodyn {
namespace cli {

namespace {

std::string vec3(const Vector3& v) {
  return "(" + format_number(v.x()) + " " + format_number(v.y()) + " " + format_number(v.z()) + ")";
}

const Mimic* mimic_of(const Model& m, int body) {
  for (const Mimic& x : m.mimics)
    if (x.joint == body) return &x;
  return nullptr;
}

void print_body(const Model& m, int i, const std::string& indent, bool last, std::ostream& os) {
  const std::string branch = indent + (i == 0 ? "" : (last ? "└─ " : "├─ "));
  const std::string next = indent + (i == 0 ? "" : (last ? "   " : "│  "));
  if (i > 0) {
    const JointType t = m.joint_type[i];
    os << branch << m.joint_name[i] << "  " << to_string(t);
    if (t != JointType::FreeFlyer) os << "  axis " << vec3(m.joint_axis[i]);
    os << "  q[" << m.idx_q[i]
       << (m.nq_joint[i] > 1 ? ":" + std::to_string(m.idx_q[i] + m.nq_joint[i]) : "") << "] v["
       << m.idx_v[i] << (m.nv_joint[i] > 1 ? ":" + std::to_string(m.idx_v[i] + m.nv_joint[i]) : "")
       << "]";
    if (t == JointType::Revolute || t == JointType::Prismatic) {
      const int iq = m.idx_q[i], iv = m.idx_v[i];
      os << "  limits [" << format_number(m.lower_position_limit[iq]) << ", "
         << format_number(m.upper_position_limit[iq]) << "]"
         << (t == JointType::Revolute ? " rad" : " m");
      if (std::isfinite(m.velocity_limit[iv]))
        os << "  |v|<=" << format_number(m.velocity_limit[iv]);
      if (std::isfinite(m.effort_limit[iv])) os << "  |tau|<=" << format_number(m.effort_limit[iv]);
    }
    if (const Mimic* x = mimic_of(m, i))
      os << "  [mimic of " << x->mimicked << " x" << format_number(x->multiplier) << " + "
         << format_number(x->offset) << ", loaded as independent joint]";
    os << "\n";
  }
  os << next << (i == 0 ? "" : "   ") << "body " << m.body_name[i];
  if (i == 0) os << " (world)";
  else
    os << "  mass " << format_number(m.inertia[i].mass()) << " kg  com "
       << vec3(m.inertia[i].com());
  os << "\n";
  std::string attached;
  for (const Frame& f : m.frames)
    if (f.body == i && f.type == FrameType::Body && f.name != m.body_name[i])
      attached += (attached.empty() ? "" : ", ") + f.name;
  if (!attached.empty())
    os << next << (i == 0 ? "" : "   ") << "  fixed links: " << attached << "\n";
  const auto& ch = m.children[i];
  for (size_t k = 0; k < ch.size(); ++k) print_body(m, ch[k], next, k + 1 == ch.size(), os);
}

}  // namespace

int info_command(const InfoOptions& opt) {
  const Model m = load_model(opt.model, opt.floating_base, opt.strict, opt.package_paths);
  if (opt.json) {
    nlohmann::json j = model_json(m);
    j["total_mass"] = m.total_mass();
    j["gravity"] = to_json_vector(m.gravity);
    for (int i = 1; i < m.nbodies; ++i) {
      nlohmann::json& jj = j["joints"][i - 1];
      jj["parent_body"] = m.body_name[m.parent[i]];
      jj["body"] = m.body_name[i];
      jj["axis"] = to_json_vector(m.joint_axis[i]);
      jj["lower"] = to_json_vector(m.lower_position_limit.segment(m.idx_q[i], m.nq_joint[i]));
      jj["upper"] = to_json_vector(m.upper_position_limit.segment(m.idx_q[i], m.nq_joint[i]));
      jj["velocity_limit"] = to_json_vector(m.velocity_limit.segment(m.idx_v[i], m.nv_joint[i]));
      jj["effort_limit"] = to_json_vector(m.effort_limit.segment(m.idx_v[i], m.nv_joint[i]));
      jj["mass"] = m.inertia[i].mass();
      if (const Mimic* x = mimic_of(m, i))
        jj["mimic"] = {
            {"joint", x->mimicked}, {"multiplier", x->multiplier}, {"offset", x->offset}};
    }
    nlohmann::json frames = nlohmann::json::array();
    for (const Frame& f : m.frames)
      frames.push_back({{"name", f.name},
                        {"type", to_string(f.type)},
                        {"body", m.body_name[f.body]}});
    j["frame_details"] = frames;
    nlohmann::json warnings = nlohmann::json::array();
    for (const ModelWarning& w : m.warnings)
      warnings.push_back({{"kind", to_string(w.kind)}, {"link", w.link}, {"message", w.message}});
    j["warnings"] = warnings;
    nlohmann::json shapes = nlohmann::json::array();
    for (const Shape& s : m.shapes) {
      nlohmann::json js = {{"link", s.link},
                           {"collision", s.collision},
                           {"type", to_string(s.type)},
                           {"origin", {{"p", to_json_vector(s.T_LS.r)}, {"R", to_json(s.T_LS.C)}}},
                           {"size", to_json_vector(s.size)}};
      if (s.type == ShapeType::Mesh) {
        js["filename"] = s.filename;
        js["path"] = s.path.empty() ? nlohmann::json() : nlohmann::json(s.path);
        js["scale"] = to_json_vector(s.scale);
      }
      shapes.push_back(std::move(js));
    }
    j["shapes"] = shapes;
    j["armature"] = to_json_vector(m.armature);
    // JSON has no infinity: unlimited values are written as null.
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::ostringstream os;
  int moving = m.nbodies - 1;
  os << m.name << ": " << (m.floating_base ? "floating base" : "fixed base") << ", nq " << m.nq
     << ", nv " << m.nv << ", " << moving << " moving joints, " << m.frames.size()
     << " frames, total mass " << format_number(m.total_mass()) << " kg (moving bodies)\n";
  os << "gravity " << vec3(m.gravity) << " m/s^2 (world frame)\n\n";
  print_body(m, 0, "", true, os);
  os << "\ncoordinates (idx_q / idx_v):\n";
  for (int i = 1; i < m.nbodies; ++i) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-32s %-11s q %2d..%-2d v %2d..%-2d%s\n",
                  m.joint_name[i].c_str(), to_string(m.joint_type[i]), m.idx_q[i],
                  m.idx_q[i] + m.nq_joint[i] - 1, m.idx_v[i], m.idx_v[i] + m.nv_joint[i] - 1,
                  mimic_of(m, i) ? "  (mimic)" : "");
    os << line;
  }
  if (m.floating_base)
    os << "  free-flyer: q = [x y z qw qx qy qz] (world position, quaternion w first); "
          "v = [I_v_B (world axes); B_omega (base axes)]\n";
  if (!m.mimics.empty())
    os << "  " << m.mimics.size() << " mimic joint(s) loaded as independent coordinates\n";
  int meshes = 0, missing = 0;
  for (const Shape& s : m.shapes)
    if (s.type == ShapeType::Mesh) {
      ++meshes;
      if (s.path.empty()) ++missing;
    }
  if (!m.shapes.empty()) {
    os << "shapes: " << m.shapes.size() << " (" << meshes << " meshes";
    if (missing > 0) os << ", " << missing << " not found: give --package-path";
    os << ")\n";
  }
  for (const ModelWarning& w : m.warnings) os << "warning: " << w.message << "\n";
  std::cout << os.str();
  return 0;
}

}  // namespace cli
}  // namespace rodyn
