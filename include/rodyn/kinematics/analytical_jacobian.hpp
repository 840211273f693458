#pragma once
/// Analytical Jacobian of a frame for any rotation parametrization χ of its orientation.

#include <Eigen/Core>

#include "rodyn/math/rotation_rates.hpp"
#include "rodyn/model/data.hpp"
#include "rodyn/model/model.hpp"

namespace rodyn {

/// Analytical Jacobian J_A ((3+n_χ)×nv) of frame F: the derivative of the pose parameters
/// [I_r_IF; χ(C_IF)] along the generalized velocity u,
///   d/dt [I_r_IF; χ] = J_A u,   J_A = [I_J_P; E_R⁻¹(χ) I_J_R]
/// where [I_J_P; I_J_R] is F's geometric Jacobian in world axes (frame_jacobian, World) and
/// E_R⁻¹ the inertial-frame inverse rate map of the parametrization (χ̇ = E_R⁻¹(χ) I_ω_IF).
/// χ = parametrize(p, C_IF): Euler angles in euler_from_rotation's ranges, rotation vector
/// with |φ| ≤ π, quaternion [w, x, y, z] with w ≥ 0 (n_χ = 4).
/// Ref: [RD: 2.4 analytical Jacobian], [Siciliano 2009, 3.6].
/// Needs compute_joint_jacobians(q) first. Allocates the result.
/// @param frame frame index; p the parametrization of C_IF
/// @return J_A, rows [position (3); χ (parametrization_size(p))]
/// @throws StateError if the Jacobians were not computed; NameError for a bad frame index;
///         DomainError at a singularity of the parametrization (Euler gimbal lock,
///         |φ| = 2πk), naming it
Eigen::MatrixXd analytical_jacobian(const Model& model, const Data& data, int frame,
                                    RotationParametrization p);

/// The analytical velocity of frame F, the rate of its pose parameters:
///   [I_ṙ_IF; χ̇] = J_A u
/// Ref: [RD: 2.4]. Needs compute_joint_jacobians(q) first. Allocates the result.
/// @param u (nv) generalized velocities
/// @throws SizeError if u has the wrong size; as analytical_jacobian otherwise
Eigen::VectorXd analytical_velocity(const Model& model, const Data& data, int frame,
                                    RotationParametrization p,
                                    const Eigen::Ref<const Eigen::VectorXd>& u);

/// The pose parameters of frame F whose rates analytical_jacobian returns:
///   x = [I_r_IF; χ(C_IF)]   (3 + n_χ)
/// Ref: [RD: 2.4]. Needs forward_kinematics(q) first. Allocates the result.
/// @throws StateError if the placements were not computed; NameError for a bad frame index
Eigen::VectorXd frame_pose_parameters(const Model& model, const Data& data, int frame,
                                      RotationParametrization p);

}  // namespace rodyn
