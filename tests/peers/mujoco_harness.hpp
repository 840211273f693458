#pragma once
// MuJoCo 2.2 as an oracle: a MuJoCo model compiled from the same URDF as a rodyn Model, with
// rodyn's exact inertias written into it and the coordinate mapping between them (by name).

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "rodyn/math/transform.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {
namespace peers {

/// An mjModel/mjData pair for a rodyn Model (owning, move-only).
///   - compiled from the URDF without <visual>/<collision>; floating models get a `world` link
///     and a floating joint `root_joint` (MuJoCo makes it a free joint: qpos [r; w x y z],
///     qvel [I_v; B_ω] — rodyn's convention, so the mapping is the identity per joint);
///   - body_mass/ipos/iquat/inertia overwritten from rodyn's (already fused) body inertias,
///     body_sameframe/body_simple/dof_simplenum cleared so the new inertial frames are used,
///     body_subtreemass recomputed;
///   - damping, armature, friction loss, stiffness and joint limits zeroed, constraints disabled,
///     gravity set to the model's.
struct MjPeer {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<int> qpos_of_q;  ///< MuJoCo qpos index of rodyn configuration index (nq)
  std::vector<int> dof_of_v;   ///< MuJoCo dof index of rodyn velocity index (nv)
  std::vector<int> body_of;    ///< MuJoCo body id of rodyn body i (nbodies; 0 = world)

  MjPeer() = default;
  MjPeer(const MjPeer&) = delete;
  MjPeer& operator=(const MjPeer&) = delete;
  MjPeer(MjPeer&& o) noexcept;
  MjPeer& operator=(MjPeer&& o) noexcept;
  ~MjPeer();
};

/// Compiles `urdf_path` for `model` (floating when model.floating_base) as described above.
/// @throws std::runtime_error on a compile error or a body/joint that cannot be mapped
MjPeer make_mujoco(const Model& model, const std::string& urdf_path);

/// The same robot with contacts, for contact simulations side by side: make_mujoco's model
/// written out (mj_saveLastXML) with a plane z = 0 (geom `floor`) in the world and a sphere of
/// radius `foot_radius` centred at each foot frame (geom named after the frame, on the MuJoCo
/// body its rodyn body maps to), compiled again; the round trip's 6-digit body placements and
/// joint axes are replaced by the URDF compile's, then the rest as make_mujoco (exact inertias,
/// no damping/armature/limits), mj_setConst for the exact inertias. Only feet-floor pairs
/// collide (spheres contype 1 conaffinity 0, the plane contype 0 conaffinity 1), condim 3,
/// sliding friction mu on both geoms; constraints enabled, Newton solver, elliptic cones,
/// no noslip, MuJoCo's default solref/solimp. opt.timestep is left at MuJoCo's 2 ms.
/// @throws std::runtime_error as make_mujoco, or for a foot frame on the world body
MjPeer make_mujoco_with_contacts(const Model& model, const std::string& urdf_path,
                                 const std::vector<std::string>& foot_frames, double foot_radius,
                                 double mu);

/// Writes q (nq) and u (nv) into d->qpos / d->qvel.
void set_state(const Model& model, MjPeer& p, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& u);

/// Writes a rodyn velocity-indexed vector (nv) into a MuJoCo dof-indexed array.
void to_dofs(const MjPeer& p, const Eigen::Ref<const Eigen::VectorXd>& x, mjtNum* out);

/// A MuJoCo dof-indexed array → rodyn velocity order (nv).
Eigen::VectorXd from_dofs(const MjPeer& p, const mjtNum* x);

/// A row-major 3×nv MuJoCo Jacobian block → 3×nv in rodyn column order.
Eigen::MatrixXd from_jac(const MjPeer& p, const mjtNum* jac);

/// The dense nv×nv mass matrix (mj_fullM of d->qM, needs mj_crb) in rodyn order.
Eigen::MatrixXd full_mass_matrix(const MjPeer& p);

/// World pose of MuJoCo body b (d->xpos, d->xmat; needs mj_kinematics).
Transform body_pose(const MjPeer& p, int b);

}  // namespace peers
}  // namespace rodyn
