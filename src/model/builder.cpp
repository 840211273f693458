#include "rodyn/model/builder.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "rodyn/core/error.hpp"

namespace rodyn {

namespace {

bool finite(const Transform& T) { return T.C.allFinite() && T.r.allFinite(); }

// Mass ≥ 0 and Θ_C a physical inertia: symmetric, principal moments ≥ 0 and satisfying the
// triangle inequality A + B ≥ C. Violations up to kInertiaTolerance (absolute, kg·m²) or a
// relative 1e-6 are accepted with a warning: published URDFs carry placeholder inertias such
// as ANYmal's 1e-6 "dummy" base (all six entries 1e-6), which Pinocchio also accepts.
constexpr double kInertiaTolerance = 1e-5;

void validate_inertia(const std::string& link, const SpatialInertia& I,
                      std::vector<std::string>& warnings) {
  const double m = I.mass();
  if (!std::isfinite(m) || !I.first_moment().allFinite() || !I.inertia_origin().allFinite())
    throw ModelError("link '" + link + "': non-finite inertial parameters");
  if (m < 0.0) throw ModelError("link '" + link + "': negative mass " + std::to_string(m));
  const Matrix3 Ic = I.inertia_com();
  const double scale = Ic.cwiseAbs().maxCoeff();
  if ((Ic - Ic.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(scale, 1e-12))
    throw ModelError("link '" + link + "': inertia matrix is not symmetric");
  if (m == 0.0 && I.first_moment().norm() > 0.0)
    throw ModelError("link '" + link + "': massless link with a non-zero first moment");
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Matrix3>(Ic).eigenvalues();
  const double tol = std::max(kInertiaTolerance, 1e-6 * scale);
  const double violation = std::max(-l.minCoeff(), l[2] - l[0] - l[1]);
  const std::string moments = std::to_string(l[0]) + ", " + std::to_string(l[1]) + ", " +
                              std::to_string(l[2]);
  if (violation > tol)
    throw ModelError("link '" + link + "': non-physical inertia, principal moments " + moments +
                     (l.minCoeff() < -tol ? " include a negative moment"
                                          : " violate the triangle inequality A + B >= C"));
  if (violation > 1e-12 * std::max(scale, 1e-300))
    warnings.push_back("link '" + link + "': inertia slightly non-physical (principal moments " +
                       moments + "), accepted within tolerance");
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
  if (!finite(T_parent_joint))
    throw ModelError("joint '" + joint_name + "': non-finite origin");
  Vector3 a = axis;
  if (type != JointType::FreeFlyer) {
    if (!a.allFinite() || a.norm() < 1e-12)
      throw ModelError("joint '" + joint_name + "': axis must be a non-zero finite vector");
    a.normalize();
  } else {
    a.setZero();
  }
  validate_inertia(link_name, inertia, model_.warnings);
  if (std::isnan(limits.lower) || std::isnan(limits.upper) || limits.lower > limits.upper)
    throw ModelError("joint '" + joint_name + "': invalid position limits [" +
                     std::to_string(limits.lower) + ", " + std::to_string(limits.upper) + "]");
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
  validate_inertia(link_name, inertia_in_link, model_.warnings);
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

void index_frames(Model& m) {
  m.frame_index_.clear();
  // A Body frame wins a name clash (a link and a joint may share a name).
  for (int k = 0; k < static_cast<int>(m.frames.size()); ++k)
    if (m.frames[k].type == FrameType::Body) m.frame_index_.emplace(m.frames[k].name, k);
  for (int k = 0; k < static_cast<int>(m.frames.size()); ++k)
    m.frame_index_.emplace(m.frames[k].name, k);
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
  // Subtree sizes (leaves to root) and whether each subtree is a consecutive index range.
  m.subtree_nv = m.nv_joint;
  std::vector<int> count(m.nbodies, 1), last(m.nbodies);
  for (int i = 0; i < m.nbodies; ++i) last[i] = i;
  for (int i = m.nbodies - 1; i >= 1; --i) {
    const int p = m.parent[i];
    m.subtree_nv[p] += m.subtree_nv[i];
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
  index_frames(m);
  return m;
}

int add_frame(Model& model, const std::string& name, const std::string& body_or_frame,
              const Transform& T) {
  if (!T.C.allFinite() || !T.r.allFinite())
    throw DomainError("frame '" + name + "': non-finite placement");
  if (model.has_frame(name))
    throw ModelError("frame '" + name + "' already exists");
  const Frame& base = model.frames[model.frame_id(body_or_frame)];
  model.frames.push_back({name, FrameType::User, base.body, base.T_BF * T});
  index_frames(model);
  return static_cast<int>(model.frames.size()) - 1;
}

}  // namespace rodyn
