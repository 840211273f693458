#include "kdl_harness.hpp"

#include <stdexcept>

#include <kdl_parser/kdl_parser.hpp>

namespace rodyn {
namespace peers {

namespace {

int rodyn_v_of(const Model& model, const std::string& joint) {
  if (!model.has_joint(joint))
    throw std::runtime_error("KDL joint '" + joint + "' is not a moving joint of " + model.name);
  const int i = model.joint_id(joint);
  if (model.nv_joint[i] != 1)
    throw std::runtime_error("joint '" + joint + "' is not a 1-dof joint in rodyn");
  return model.idx_v[i];
}

}  // namespace

KdlModel make_kdl(const Model& model, const std::string& urdf_xml, const std::string& root_link,
                  const std::string& tip_link) {
  KdlModel k;
  // kdl_parser drops (and warns about) the inertia of the URDF root link: give it a massless
  // massless anchor parent. For a fixed base the root link is welded to the world, so nothing is lost.
  std::string xml = urdf_xml;
  const std::string urdf_root = model.floating_base ? model.body_name[1] : model.body_name[0];
  const std::size_t robot = xml.find("<robot");
  if (robot == std::string::npos) throw std::runtime_error("no <robot> element");
  xml.insert(xml.find('>', robot) + 1,
             "\n  <link name=\"kdl_root_anchor\"/>\n  <joint name=\"kdl_root_anchor_joint\" "
             "type=\"fixed\"><parent link=\"kdl_root_anchor\"/><child link=\"" +
                 urdf_root + "\"/></joint>\n");
  if (!kdl_parser::treeFromString(xml, k.tree))
    throw std::runtime_error("kdl_parser failed on " + model.name);
  if (!k.tree.getChain(root_link, tip_link, k.chain))
    throw std::runtime_error("no KDL chain " + root_link + " -> " + tip_link);
  for (const KDL::Segment& s : k.chain.segments)
    if (s.getJoint().getType() != KDL::Joint::None)
      k.chain_v.push_back(rodyn_v_of(model, s.getJoint().getName()));
  k.tree_v.assign(k.tree.getNrOfJoints(), -1);
  for (const auto& el : k.tree.getSegments()) {
    const KDL::Segment& s = GetTreeElementSegment(el.second);
    if (s.getJoint().getType() == KDL::Joint::None) continue;
    k.tree_v[GetTreeElementQNr(el.second)] = rodyn_v_of(model, s.getJoint().getName());
  }
  k.gravity = KDL::Vector(model.gravity.x(), model.gravity.y(), model.gravity.z());
  return k;
}

void to_kdl(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<int>& map,
            KDL::JntArray& out) {
  if (out.rows() != map.size()) out.resize(static_cast<unsigned>(map.size()));
  for (std::size_t j = 0; j < map.size(); ++j) out(static_cast<unsigned>(j)) = x[map[j]];
}

void from_kdl(const KDL::JntArray& a, const std::vector<int>& map, Eigen::Ref<Eigen::VectorXd> x) {
  for (std::size_t j = 0; j < map.size(); ++j) x[map[j]] = a(static_cast<unsigned>(j));
}

Transform to_transform(const KDL::Frame& F) {
  Transform T;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.C(r, c) = F.M(r, c);
    T.r[r] = F.p[r];
  }
  return T;
}

Eigen::MatrixXd to_rodyn_columns(const KDL::Jacobian& J, const std::vector<int>& map, int nv) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(6, nv);
  for (std::size_t j = 0; j < map.size(); ++j)
    for (int r = 0; r < 6; ++r)
      out(r, map[j]) = J(static_cast<unsigned>(r), static_cast<unsigned>(j));
  return out;
}

Eigen::MatrixXd to_rodyn_matrix(const KDL::JntSpaceInertiaMatrix& H, const std::vector<int>& map,
                                int nv) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(nv, nv);
  for (std::size_t a = 0; a < map.size(); ++a)
    for (std::size_t b = 0; b < map.size(); ++b)
      out(map[a], map[b]) = H(static_cast<unsigned>(a), static_cast<unsigned>(b));
  return out;
}

}  // namespace peers
}  // namespace rodyn
