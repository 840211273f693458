#pragma once
// The CRBA passes on validated inputs, shared by crba (into data.M) and compute_minverse
// (into data.Minv, which it then factorizes in place). Not public API.
#include <Eigen/Core>

#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {
namespace internal {

/// What crba_passes writes into M.
enum class CrbaOutput {
  Full,             ///< all of M: both triangles, zeros between branches (crba)
  UpperStructural,  ///< only M_jk for j ∈ anc(k) ∪ {k}; every other entry is left as it was
};

/// M(q) by the composite-rigid-body algorithm (src/dynamics/crba.cpp), written into `M`
/// (nv×nv) as `output` says. Also sets data.crba.T_pB and data.Ic; touches neither the
/// kinematics results nor data.stage. `q` (nq) must have been validated. No heap allocation.
void crba_passes(const Model& model, Data& data, const double* q, Eigen::MatrixXd& M,
                 CrbaOutput output);

}  // namespace internal
}  // namespace rodyn
