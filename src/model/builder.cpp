#include "rodyn/core/format.hpp"
#include "rodyn/model/builder.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>

#include "rodyn/core/error.hpp"

namespace rodyn {

namespace {

bool finite(const Transform& T) { return T.C.allFinite() && T.r.allFinite(); }

// The moment checks (docs/model.md, "Loading policy"). A check fails only beyond
//   tol = max(kMomentRelative · max|λ|, kMomentAbsolute + ν)
// where ν bounds the rounding of the URDF → (m, h, Θ_O) → Θ_C round trip. Below it a
// violation is rounding noise (icub's ixz = 1.35525e-20 on an otherwise zero tensor, a thin
// disk's A + B = C printed with 7 digits), not a modelling error.
constexpr double kMomentRelative = 1e-6;
constexpr double kMomentAbsolute = 1e-14;  // kg·m²: 1 g at a 3 µm radius
constexpr double kStandInMass = 1e-5;      // kg: a stand-in for "massless"

// Classifies the inertia of one link. Non-finite values and an asymmetric Θ_C (impossible
// from a URDF, which gives six entries) are errors; physical implausibility is a warning
// (at most one per link), thrown as ModelError instead when `strict`.
void check_link_inertia(const std::string& link, const SpatialInertia& I, bool strict,
                        std::vector<ModelWarning>& warnings) {
  const double m = I.mass();
  if (!std::isfinite(m) || !I.first_moment().allFinite() || !I.inertia_origin().allFinite())
    throw ModelError("link '" + link + "': non-finite inertial parameters");
  if (m == 0.0 && I.first_moment().norm() > 0.0)
    throw ModelError("link '" + link + "': massless link with a non-zero first moment");
  Matrix3 Ic = I.inertia_com();
  const double nu = 64.0 * std::numeric_limits<double>::epsilon() *
                    (I.inertia_origin().cwiseAbs().maxCoeff() +
                     (m != 0.0 ? I.first_moment().squaredNorm() / std::abs(m) : 0.0));
  if ((Ic - Ic.transpose()).cwiseAbs().maxCoeff() > 1e-9 * Ic.cwiseAbs().maxCoeff() + nu)
    throw ModelError("link '" + link + "': inertia matrix is not symmetric");
  Ic = 0.5 * (Ic + Ic.transpose()).eval();
  const Vector3 l =
      Eigen::SelfAdjointEigenSolver<Matrix3>(Ic, Eigen::EigenvaluesOnly).eigenvalues();
  const double scale = l.cwiseAbs().maxCoeff();
  const double tol = std::max(kMomentRelative * scale, kMomentAbsolute + nu);
  const bool zero_tensor = scale <= tol;
  const std::string moments = "principal moments (" + format_number(l[0]) + ", " +
                              format_number(l[1]) + ", " + format_number(l[2]) + ") kg m^2";
  auto warn = [&](ModelWarningKind kind, const std::string& what) {
    const std::string message = "link '" + link + "': " + what;
    if (strict) throw ModelError(message + " (strict load)");
    warnings.push_back({kind, link, message});
  };
  if (m < 0.0)
    return warn(ModelWarningKind::NegativeMass, "negative mass " + format_number(m) + " kg");
  if (m == 0.0 && zero_tensor) return;  // a massless connector link: judged per body in build()
  if (m == 0.0)
    return warn(ModelWarningKind::PlaceholderInertia,
                "stand-in inertia: zero mass with a non-zero inertia tensor (" + moments + ")");
  if (m < kStandInMass)
    return warn(ModelWarningKind::PlaceholderInertia,
                "stand-in inertia: mass " + format_number(m) + " kg below " +
                    format_number(kStandInMass) + " kg, a stand-in for a massless link (" +
                    moments + ")");
  if (!zero_tensor && l[1] <= tol && l[0] >= -tol)
    return warn(ModelWarningKind::PlaceholderInertia,
                "stand-in inertia: a rank-one tensor (such as the same value in all six "
                "entries), " +
                    moments);
  if (zero_tensor)
    return warn(ModelWarningKind::NonPositiveMoment,
                "zero inertia tensor with mass " + format_number(m) + " kg (a point mass)");
  if (l[0] < -tol)
    return warn(ModelWarningKind::NonPositiveMoment,
                "non-physical inertia: negative principal moment, " + moments);
  if (l[0] <= tol)
    return warn(ModelWarningKind::NonPositiveMoment,
                "zero principal moment (a thin rod or disk idealisation), " + moments);
  const double excess = l[2] - l[0] - l[1];
  if (excess > tol)
    return warn(ModelWarningKind::TriangleInequality,
                "non-physical inertia: " + moments +
                    " violate the triangle inequality A + B >= C by " +
                    format_number(100.0 * excess / l[2]) + " %");
}

}  // namespace

ModelBuilder::ModelBuilder(std::string name) {
  model_.name = std::move(name);
  model_.nbodies = 1;
  model_.parent = {-1};
  model_.body_name = {"universe"};
  model_.joint_name = {"universe"};
  model_.joint_type = {JointType::Revolute};
  model_.joint_axis = {Vector3::Zero()};
  model_.T_parent_joint = {Transform()};
  model_.idx_q = {0};
  model_.idx_v = {0};
  model_.nq_joint = {0};
  model_.nv_joint = {0};
  model_.children = {{}};
  model_.inertia = {SpatialInertia()};
  model_.frames.push_back({"universe", FrameType::Body, 0, Transform()});
}

void ModelBuilder::set_world_link(const std::string& link_name) {
  model_.body_name[0] = link_name;
  model_.frames[0].name = link_name;
}

int ModelBuilder::add_joint(int parent_body, JointType type, const std::string& joint_name,
                            const Transform& T_parent_joint, const Vector3& axis,
                            const std::string& link_name, const SpatialInertia& inertia,
                            const JointLimits& limits, const JointDynamics& dynamics) {
  Model& m = model_;
  if (parent_body < 0 || parent_body >= m.nbodies)
    throw ModelError("joint '" + joint_name + "': unknown parent body " +
                     std::to_string(parent_body));
  if (!finite(T_parent_joint)) throw ModelError("joint '" + joint_name + "': non-finite origin");
  Vector3 a = axis;
  if (type != JointType::FreeFlyer) {
    if (!a.allFinite() || a.norm() < 1e-12)
      throw ModelError("joint '" + joint_name + "': axis must be a non-zero finite vector");
    a.normalize();
  } else {
    a.setZero();
  }
  check_link_inertia(link_name, inertia, strict_, model_.warnings);
  if (std::isnan(limits.lower) || std::isnan(limits.upper) || limits.lower > limits.upper)
    throw ModelError("joint '" + joint_name + "': invalid position limits [" +
                     format_number(limits.lower) + ", " + format_number(limits.upper) + "]");
  if (!(limits.velocity >= 0.0) || !(limits.effort >= 0.0))
    throw ModelError("joint '" + joint_name + "': negative or NaN velocity/effort limit");
  if (!std::isfinite(dynamics.damping) || !std::isfinite(dynamics.friction) ||
      dynamics.damping < 0.0 || dynamics.friction < 0.0)
    throw ModelError("joint '" + joint_name + "': damping and friction must be finite and >= 0");

  const int i = m.nbodies++;
  const int nqj = joint_nq(type), nvj = joint_nv(type);
  m.parent.push_back(parent_body);
  m.body_name.push_back(link_name);
  m.joint_name.push_back(joint_name);
  m.joint_type.push_back(type);
  m.joint_axis.push_back(a);
  m.T_parent_joint.push_back(T_parent_joint);
  m.idx_q.push_back(m.nq);
  m.idx_v.push_back(m.nv);
  m.nq_joint.push_back(nqj);
  m.nv_joint.push_back(nvj);
  m.children.emplace_back();
  m.children[parent_body].push_back(i);
  m.inertia.push_back(inertia);

  const double inf = std::numeric_limits<double>::infinity();
  m.lower_position_limit.conservativeResize(m.nq + nqj);
  m.upper_position_limit.conservativeResize(m.nq + nqj);
  m.velocity_limit.conservativeResize(m.nv + nvj);
  m.effort_limit.conservativeResize(m.nv + nvj);
  m.damping.conservativeResize(m.nv + nvj);
  m.friction.conservativeResize(m.nv + nvj);
  m.armature.conservativeResize(m.nv + nvj);
  m.armature.segment(m.nv, nvj).setZero();
  if (type == JointType::FreeFlyer) {
    m.lower_position_limit.segment(m.nq, 7).setConstant(-inf);
    m.upper_position_limit.segment(m.nq, 7).setConstant(inf);
    m.velocity_limit.segment(m.nv, 6).setConstant(inf);
    m.effort_limit.segment(m.nv, 6).setConstant(inf);
    m.damping.segment(m.nv, 6).setZero();
    m.friction.segment(m.nv, 6).setZero();
  } else {
    const bool unlimited = type == JointType::Continuous;
    m.lower_position_limit[m.nq] = unlimited ? -inf : limits.lower;
    m.upper_position_limit[m.nq] = unlimited ? inf : limits.upper;
    m.velocity_limit[m.nv] = limits.velocity;
    m.effort_limit[m.nv] = limits.effort;
    m.damping[m.nv] = dynamics.damping;
    m.friction[m.nv] = dynamics.friction;
  }
  for (int k = 0; k < nvj; ++k) m.dof_body.push_back(i);
  m.nq += nqj;
  m.nv += nvj;
  m.frames.push_back({joint_name, FrameType::Joint, i, Transform()});
  m.frames.push_back({link_name, FrameType::Body, i, Transform()});
  return i;
}

void ModelBuilder::add_fixed_link(int body, const std::string& joint_name,
                                  const std::string& link_name, const Transform& T_body_link,
                                  const SpatialInertia& inertia_in_link) {
  if (body < 0 || body >= model_.nbodies)
    throw ModelError("fixed joint '" + joint_name + "': unknown body " + std::to_string(body));
  if (!finite(T_body_link)) throw ModelError("fixed joint '" + joint_name + "': non-finite origin");
  check_link_inertia(link_name, inertia_in_link, strict_, model_.warnings);
  model_.inertia[body] += inertia_in_link.transformed(T_body_link);
  model_.frames.push_back({joint_name, FrameType::FixedJoint, body, T_body_link});
  model_.frames.push_back({link_name, FrameType::Body, body, T_body_link});
}

int ModelBuilder::add_frame(const std::string& name, int body, const Transform& T_BF,
                            FrameType type) {
  if (body < 0 || body >= model_.nbodies)
    throw ModelError("frame '" + name + "': unknown body " + std::to_string(body));
  if (!finite(T_BF)) throw ModelError("frame '" + name + "': non-finite placement");
  model_.frames.push_back({name, type, body, T_BF});
  return static_cast<int>(model_.frames.size()) - 1;
}

void ModelBuilder::add_mimic(const std::string& joint, const std::string& mimicked,
                             double multiplier, double offset) {
  mimics_.push_back({joint, mimicked, multiplier, offset});
}

void ModelBuilder::set_gravity(const Vector3& I_g) {
  if (!I_g.allFinite()) throw ModelError("gravity: non-finite value");
  model_.gravity = I_g;
}

namespace {

// MasslessBody warnings: a moving body whose merged inertia has zero mass. With nothing
// massive in its subtree, M(q) is singular at its joint (no inertia resists its motion).
void warn_massless_bodies(Model& m, bool strict) {
  std::vector<double> subtree(m.nbodies, 0.0);  // Σ (m + |Θ_O|) over the subtree
  for (int i = m.nbodies - 1; i >= 1; --i) {
    subtree[i] += m.inertia[i].mass() + m.inertia[i].inertia_origin().cwiseAbs().maxCoeff();
    subtree[m.parent[i]] += subtree[i];
  }
  for (int i = 1; i < m.nbodies; ++i) {
    if (m.inertia[i].mass() != 0.0) continue;
    const std::string& link = m.body_name[i];
    bool seen = false;
    for (const ModelWarning& w : m.warnings) seen = seen || w.link == link;
    if (seen) continue;
    std::string message = "link '" + link + "': zero mass on a moving body (joint '" +
                          m.joint_name[i] + "')";
    if (subtree[i] == 0.0)
      message +=
          " with no mass or inertia below it: M is singular at that joint (aba and "
          "compute_minverse report it; set_armature or a fixed joint makes it solvable)";
    else if (!m.children[i].empty())
      message += " with " + std::to_string(m.children[i].size()) + " child bod" +
                 (m.children[i].size() == 1 ? "y" : "ies") +
                 " (a massless connector link between joints)";
    else continue;  // rotational inertia only: already warned as a stand-in inertia
    if (strict) throw ModelError(message + " (strict load)");
    m.warnings.push_back({ModelWarningKind::MasslessBody, link, message});
  }
}

}  // namespace

Model ModelBuilder::build() const {
  Model m = model_;
  m.body_index_.clear();
  m.joint_index_.clear();
  for (int i = 0; i < m.nbodies; ++i) {
    if (!m.body_index_.emplace(m.body_name[i], i).second)
      throw ModelError("duplicate link name '" + m.body_name[i] + "'");
    if (i > 0 && !m.joint_index_.emplace(m.joint_name[i], i).second)
      throw ModelError("duplicate joint name '" + m.joint_name[i] + "'");
  }
  m.floating_base = m.nbodies > 1 && m.joint_type[1] == JointType::FreeFlyer && m.parent[1] == 0;
  for (int i = 2; i < m.nbodies; ++i)
    if (m.joint_type[i] == JointType::FreeFlyer && m.parent[i] != 0)
      throw ModelError("joint '" + m.joint_name[i] + "': a free-flyer must attach to the world");
  // λ(k) on velocity coordinates: the previous coordinate of the same joint, else the last
  // coordinate of the nearest moving ancestor.
  m.dof_parent.assign(m.nv, -1);
  for (int i = 1; i < m.nbodies; ++i) {
    int prev = -1;
    for (int p = m.parent[i]; p > 0; p = m.parent[p])
      if (m.nv_joint[p] > 0) {
        prev = m.idx_v[p] + m.nv_joint[p] - 1;
        break;
      }
    for (int k = 0; k < m.nv_joint[i]; ++k) {
      m.dof_parent[m.idx_v[i] + k] = prev;
      prev = m.idx_v[i] + k;
    }
  }
  // Subtree sizes and velocity-index ends (leaves to root), and whether each subtree is a
  // consecutive index range.
  m.subtree_nv = m.nv_joint;
  m.subtree_v_end.resize(m.nbodies);
  for (int i = 0; i < m.nbodies; ++i) m.subtree_v_end[i] = m.idx_v[i] + m.nv_joint[i];
  std::vector<int> count(m.nbodies, 1), last(m.nbodies);
  for (int i = 0; i < m.nbodies; ++i) last[i] = i;
  for (int i = m.nbodies - 1; i >= 1; --i) {
    const int p = m.parent[i];
    m.subtree_nv[p] += m.subtree_nv[i];
    m.subtree_v_end[p] = std::max(m.subtree_v_end[p], m.subtree_v_end[i]);
    count[p] += count[i];
    last[p] = std::max(last[p], last[i]);
  }
  m.subtrees_contiguous = true;
  for (int i = 0; i < m.nbodies; ++i)
    if (last[i] - i + 1 != count[i]) m.subtrees_contiguous = false;
  m.mimics.clear();
  for (const auto& pm : mimics_) {
    const auto it = m.joint_index_.find(pm.joint);
    if (it == m.joint_index_.end()) continue;  // mimic on a fixed joint: no coordinate, no effect
    m.mimics.push_back({it->second, pm.mimicked, pm.multiplier, pm.offset});
  }
  warn_massless_bodies(m, strict_);
  m.index_frames();
  return m;
}

int add_frame(Model& model, const std::string& name, const std::string& body_or_frame,
              const Transform& T) {
  if (!T.C.allFinite() || !T.r.allFinite())
    throw DomainError("frame '" + name + "': non-finite placement");
  if (model.has_frame(name)) throw ModelError("frame '" + name + "' already exists");
  const Frame& base = model.frames[model.frame_id(body_or_frame)];
  model.frames.push_back({name, FrameType::User, base.body, base.T_BF * T});
  model.index_frames();
  return static_cast<int>(model.frames.size()) - 1;
}

void set_armature(Model& model, const std::string& joint, double armature) {
  if (!std::isfinite(armature) || armature < 0.0)
    throw DomainError("armature of joint '" + joint + "': expected a finite value >= 0, got " +
                      format_number(armature));
  const int i = model.joint_id(joint);
  model.armature.segment(model.idx_v[i], model.nv_joint[i]).setConstant(armature);
}

void set_armature(Model& model, const Eigen::Ref<const Eigen::VectorXd>& armature) {
  if (armature.size() != model.nv)
    throw SizeError("armature: expected " + std::to_string(model.nv) + ", got " +
                    std::to_string(armature.size()));
  for (Eigen::Index k = 0; k < armature.size(); ++k)
    if (!std::isfinite(armature[k]) || armature[k] < 0.0)
      throw DomainError("armature[" + std::to_string(k) + "]: expected a finite value >= 0, got " +
                        format_number(armature[k]));
  model.armature = armature;
}

}  // namespace rodyn
