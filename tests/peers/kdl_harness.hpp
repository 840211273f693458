#pragma once
// Orocos KDL 1.5 as an oracle: a KDL tree/chain built by kdl_parser from the same URDF as a
// rodyn Model, with the joint mapping between them (by joint name, never by index).

#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/tree.hpp>

#include "rodyn/math/transform.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {
namespace peers {

/// A KDL tree of a URDF and the chain root → tip, mapped onto a fixed-base rodyn Model.
struct KdlModel {
  KDL::Tree tree;
  KDL::Chain chain;
  std::vector<int> chain_v;  ///< rodyn velocity index of chain joint j (chain order)
  std::vector<int> tree_v;   ///< rodyn velocity index of tree joint k (KDL q_nr order)
  KDL::Vector gravity;       ///< the model's gravity
};

/// Builds the KDL tree from URDF text with kdl_parser and the chain root_link → tip_link.
/// Every movable chain/tree joint must be a 1-dof joint of `model` with the same name.
/// @throws std::runtime_error when kdl_parser fails or a joint is missing in `model`
KdlModel make_kdl(const Model& model, const std::string& urdf_xml, const std::string& root_link,
                  const std::string& tip_link);

/// x (rodyn velocity-indexed, nv) → KDL joint array in the order given by `map`.
void to_kdl(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<int>& map,
            KDL::JntArray& out);

/// KDL joint array → rodyn velocity-indexed vector (entries not in `map` are left as they are).
void from_kdl(const KDL::JntArray& a, const std::vector<int>& map, Eigen::Ref<Eigen::VectorXd> x);

/// KDL::Frame → Transform (C = M, r = p).
Transform to_transform(const KDL::Frame& F);

/// KDL::Jacobian (6×n, [v; ω], base axes, reference point at the end-effector) → 6×nv in rodyn
/// column order (columns of coordinates outside the chain are zero).
Eigen::MatrixXd to_rodyn_columns(const KDL::Jacobian& J, const std::vector<int>& map, int nv);

/// KDL joint-space matrix → nv×nv in rodyn order (rows/columns outside `map` are zero).
Eigen::MatrixXd to_rodyn_matrix(const KDL::JntSpaceInertiaMatrix& H, const std::vector<int>& map,
                                int nv);

}  // namespace peers
}  // namespace rodyn
