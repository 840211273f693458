// `rodyn ik MODEL.urdf --frame NAME --target "x y z [qw qx qy qz]" [--seed "q..."]
//            [--floating-base] [--json] [--position-only] [--restarts N] [--numerical]`
// Solver choice: the UR closed form (every solution) when the model is a Universal Robots arm
// (ur_geometry(model) succeeds, fixed base), the target is a full pose and the frame is tool0
// or any frame fixed to tool0's body (its offset is removed first); numerical solve_ik
// (damped least squares, joint limits, random restarts) otherwise or with --numerical.
// Exit status: 0 solved, 3 no solution (status printed), 1 bad input (message on stderr).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/ik/analytic_ik.hpp"
#include "rodyn/ik/inverse_kinematics.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/so3.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {
namespace cli {
namespace {

/// Numbers separated by blanks or commas; throws ParseError naming `what` otherwise.
std::vector<double> parse_numbers(const std::string& what, const std::string& text) {
  std::string s = text;
  for (char& c : s)
    if (c == ',' || c == '[' || c == ']') c = ' ';
  std::istringstream in(s);
  std::vector<double> out;
  std::string tok;
  while (in >> tok) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok.size() || !std::isfinite(v))
      throw ParseError(what + ": '" + tok + "' is not a finite number (in \"" + text + "\")");
    out.push_back(v);
  }
  return out;
}

struct Solution {
  Eigen::VectorXd q;
  double position_error = 0.0, orientation_error = 0.0;
};

std::string fmt(double x, const char* f = "%.6g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

/// The tool0 frame index when the UR closed form applies to `frame`, else -1.
int ur_tool0_for(const Model& m, int frame, bool floating_base) {
  if (floating_base || !m.has_frame("tool0")) return -1;
  try {
    (void)ur_geometry(m);
  } catch (const Error&) {
    return -1;
  }
  const int tool0 = m.frame_id("tool0");
  return m.frames[tool0].body == m.frames[frame].body ? tool0 : -1;
}

}  // namespace

int ik_command(const IkOptions& opt) {
  const Model m = load_model(opt.model, opt.floating_base, opt.strict);
  const int frame = m.frame_id(opt.frame);  // NameError naming the closest frames

  const std::vector<double> t = parse_numbers("--target", opt.target);
  if (t.size() != 3 && t.size() != 7)
    throw ParseError("--target: expected \"x y z\" or \"x y z qw qx qy qz\", got " +
                     std::to_string(t.size()) + " numbers (\"" + opt.target + "\")");
  const bool pose = t.size() == 7 && !opt.position_only;
  IkTarget target;
  Quaternion xi;
  if (t.size() == 7)
    xi = normalize_checked(Quaternion(t[3], t[4], t[5], t[6]), 1e-3, "--target quaternion");
  const Vector3 r_star(t[0], t[1], t[2]);
  target = pose ? IkTarget::pose(Transform(xi.rotation_matrix(), r_star))
                : IkTarget::position(r_star);

  Eigen::VectorXd q_seed = neutral(m);
  if (!opt.seed.empty()) {
    const std::vector<double> s = parse_numbers("--seed", opt.seed);
    if (static_cast<int>(s.size()) != m.nq)
      throw ParseError("--seed: expected nq = " + std::to_string(m.nq) + " numbers, got " +
                       std::to_string(s.size()));
    q_seed = Eigen::Map<const Eigen::VectorXd>(s.data(), m.nq);
    check_configuration(m, q_seed, "--seed");
  }
  if (opt.restarts < 0) throw ParseError("--restarts: expected N >= 0");

  Data d(m);
  auto errors_at = [&](const Eigen::VectorXd& q) {
    forward_kinematics(m, d, q);
    const Transform T = frame_placement(m, d, frame);
    Solution s;
    s.q = q;
    s.position_error = (r_star - T.r).norm();
    s.orientation_error = pose ? boxminus(target.C_star, T.C).norm() : 0.0;
    return s;
  };

  std::string solver, status;
  bool ok = false;
  int iterations = 0, attempts = 0;
  std::vector<Solution> solutions;
  const int tool0 = opt.numerical || !pose ? -1 : ur_tool0_for(m, frame, opt.floating_base);
  if (tool0 >= 0) {
    // T_I,tool0* = T_IF* · T_tool0,F⁻¹ (both frames fixed to the same body).
    const Transform T_tool0_F = m.frames[tool0].T_BF.inv_times(m.frames[frame].T_BF);
    const Transform T_star(target.C_star, target.I_r_star);
    const AnalyticIkResult r = ur_ik(m, T_star * T_tool0_F.inverse());
    solver = "analytic (UR closed form, all solutions)";
    status = to_string(r.status);
    for (const Eigen::VectorXd& q : r.solutions) {
      const bool in_limits = ((q - m.lower_position_limit).array() >= 0.0).all() &&
                             ((m.upper_position_limit - q).array() >= 0.0).all();
      if (in_limits) solutions.push_back(errors_at(q));
    }
    ok = !solutions.empty();
  } else {
    rodyn::IkOptions o;
    o.max_restarts = opt.restarts;
    o.seed = 1;
    const IkResult r = solve_ik(m, d, frame, target, q_seed, o);
    solver = "numerical (damped least squares, " + std::to_string(opt.restarts) + " restarts)";
    status = to_string(r.status);
    ok = r.status == IkStatus::Converged;
    iterations = r.iterations;
    attempts = r.attempts;
    solutions.push_back(errors_at(r.q));
  }

  const std::vector<std::string> names = m.configuration_names();
  if (opt.json) {
    nlohmann::json j;
    j["model"] = m.name;
    j["frame"] = opt.frame;
    j["target"]["mode"] = pose ? "pose" : "position";
    j["target"]["position"] = to_json_vector(r_star);
    if (pose) j["target"]["quaternion"] = to_json_vector(xi.wxyz());
    j["solver"] = tool0 >= 0 ? "analytic" : "numerical";
    j["status"] = status;
    j["success"] = ok;
    j["iterations"] = iterations;
    j["attempts"] = attempts;
    j["configuration_names"] = names;
    j["solutions"] = nlohmann::json::array();
    for (const Solution& s : solutions) {
      nlohmann::json js;
      js["q"] = to_json_vector(s.q);
      for (int i = 0; i < m.nq; ++i) js["joints"][names[i]] = s.q[i];
      js["position_error"] = s.position_error;
      js["orientation_error"] = s.orientation_error;
      j["solutions"].push_back(js);
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "model " << m.name << ", frame " << opt.frame << ", target position (" << fmt(t[0])
              << " " << fmt(t[1]) << " " << fmt(t[2]) << ") m";
    if (pose)
      std::cout << ", quaternion [w x y z] (" << fmt(xi.w()) << " " << fmt(xi.x()) << " "
                << fmt(xi.y()) << " " << fmt(xi.z()) << ")";
    else std::cout << ", orientation free";
    std::cout << "\nsolver: " << solver << "\nstatus: " << status << (ok ? "" : " (no solution)")
              << "\n";
    if (tool0 < 0) std::cout << "iterations: " << iterations << ", attempts: " << attempts << "\n";
    std::cout << (tool0 >= 0 ? "solutions within the joint limits: " : "solutions: ")
              << (tool0 >= 0 || ok ? solutions.size() : 0) << "\n";
    for (std::size_t k = 0; k < solutions.size(); ++k) {
      const Solution& s = solutions[k];
      std::cout << (ok ? "solution " + std::to_string(k + 1) : std::string("best attempt"))
                << ":\n";
      for (int i = 0; i < m.nq; ++i)
        std::cout << "  " << names[i] << " = " << fmt(s.q[i], "%.9f") << "\n";
      std::cout << "  position error " << fmt(s.position_error, "%.3e") << " m";
      if (pose) std::cout << ", orientation error " << fmt(s.orientation_error, "%.3e") << " rad";
      std::cout << "\n";
    }
  }
  return ok ? 0 : 3;
}

}  // namespace cli
}  // namespace rodyn
