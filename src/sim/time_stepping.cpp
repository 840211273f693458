// The rigid-contact time stepper (include/rodyn/sim/time_stepping.hpp).
//   kinematics   M = L Lᵀ, u̇_f = M⁻¹(τ − b − g); per pair (site S, plane (O, n)):
//                g = nᵀ(I_r_S − O) − r,  P = I_r_S − r n,  J_k = Rᵀ J_P (R = [t1 t2 n]),
//                v_n = nᵀ J_P u,  a_n = nᵀ I_a_P(u̇_f)                                (1)
//   impact       touching (g ≤ ε_g), some v_n < −ε_v:  c = J u + e [0 0 min(v_n, 0)]  (2)
//   time of impact of an open pair: smallest t ∈ (0, rem] with g + v_n t + ½ a_n t² = 0 (3)
//   sub-step τ   u_f = u + τ u̇_f,  c = J u_f                                          (4)
//   solve        G = Z Zᵀ, Z = J Bᵀ (M⁻¹ = Bᵀ B);  K_μ ∋ P ⊥ σ̃, σ = G P + c;  u⁺ = u_f + Bᵀ Zᵀ P (5)
//   positions    q⁺ = q ⊕ (τ (u + u⁺)/2 + h u_c)                                      (6)
//   correction   u_c = M⁻¹ Jᵀ P_c,  0 ≤ P_c ⊥ (G P_c)_n + min(0, g + ε_g)/h ≥ 0            (7)
//   energy       E⁺ = T(q⁺, u⁺) + U_g(q⁺) ≤ E⁻ + τᵀ Δq, else (contacts active) u⁺ ← α u⁺,
//                (flight) u⁺ ← u_lock + β (u⁺ − u_lock), A_G u_lock = A_G u⁺, u_lock,j = 0  (8)
//                [Hairer, Lubich, Wanner 2006, IV.4]
#include "rodyn/sim/time_stepping.hpp"

#include <cmath>

#include <Eigen/LU>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/core/format.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/energy.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/sim/integrator.hpp"

namespace rodyn {

namespace {

// [t1 t2 n] with t1 ⟂ n picked away from n
Matrix3 contact_frame(const Vector3& n) {
  const Vector3 a = std::abs(n.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  const Vector3 t1 = (a - n.dot(a) * n).normalized();
  Matrix3 R;
  R << t1, n.cross(t1), n;
  return R;
}

// (3): first t in (0, t_max) with g + v t + ½ a t² ≤ 0, or t_max
double time_of_impact(double g, double v, double a, double t_max) {
  double t = t_max;
  auto take = [&](double r) {
    if (r > 0.0 && r < t) t = r;
  };
  if (std::abs(a) < 1e-12) {
    if (v < 0.0) take(-g / v);
    return t;
  }
  const double disc = v * v - 2.0 * a * g;
  if (disc < 0.0) return t;
  const double s = std::sqrt(disc);
  const double q = -0.5 * (v + std::copysign(s, v));  // stable roots q/(a/2) and g/q
  if (q != 0.0) {
    take(q / (0.5 * a));
    take(g / q);
  }
  return t;
}

}  // namespace

const char* to_string(ContactModel model) {
  return model == ContactModel::Rigid ? "rigid" : "penalty";
}

ContactModel parse_contact_model(const std::string& name) {
  if (name == "penalty") return ContactModel::Penalty;
  if (name == "rigid") return ContactModel::Rigid;
  throw NameError("unknown contact model '" + name + "' (known: penalty, rigid)");
}

RigidContactStepper::RigidContactStepper(const Model& model, const Environment& environment,
                                         TimeSteppingOptions options)
    : model_(model), env_(environment), options_(options), data_(model) {
  for (ContactPlane& p : env_.planes) {
    normalize_plane(p);
    const std::string w = "plane '" + p.name + "'";
    if (!(p.restitution >= 0.0 && p.restitution <= 1.0))
      throw DomainError(w + ": restitution must be in [0, 1], got " + format_number(p.restitution));
    R_plane_.push_back(contact_frame(p.I_n));
    plane_body_.push_back(p.body.empty() ? 0 : model.body_id(p.body));
  }
  for (const ContactPoint& c : env_.points)
    sites_.push_back(resolve_contact_site(model, c.name, c.frame, c.body, c.offset,
                                          "contact point"));
  for (const ContactSphere& c : env_.spheres) {
    ContactSite s =
        resolve_contact_site(model, c.name, c.frame, c.body, c.offset, "contact sphere");
    if (!(c.radius > 0.0) || !std::isfinite(c.radius))
      throw DomainError("contact sphere '" + s.name + "': radius must be > 0");
    s.radius = c.radius;
    sites_.push_back(s);
  }
  for (const ContactBox& c : env_.boxes) {
    const ContactSite centre =
        resolve_contact_site(model, c.name, c.frame, c.body, c.offset, "contact box");
    if (!(c.half_extents.minCoeff() > 0.0) || !c.half_extents.allFinite())
      throw DomainError("contact box '" + centre.name + "': half extents must be > 0");
    // corners in the frame's (or body's) axes, then in body axes
    const Matrix3 C_BF = c.frame.empty() ? Matrix3::Identity()
                                         : model.frames[model.frame_id(c.frame)].T_BF.C;
    for (int k = 0; k < 8; ++k) {
      const Vector3 sign((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
      ContactSite s = centre;
      s.name = centre.name + "_corner" + std::to_string(k);
      s.B_r_BS = centre.B_r_BS + C_BF * sign.cwiseProduct(c.half_extents);
      sites_.push_back(s);
    }
  }
  if (!(options_.contact_tolerance > 0.0) || !std::isfinite(options_.contact_tolerance))
    throw DomainError("time stepping: contact_tolerance must be a finite value > 0");
  check_nonnegative("time stepping: impact_velocity", options_.impact_velocity);
  check_nonnegative("time stepping: event_resolution", options_.event_resolution);
  if (options_.max_events < 2) throw DomainError("time stepping: max_events must be >= 2");
  if (options_.substep_merge < 1) throw DomainError("time stepping: substep_merge must be >= 1");

  for (const ContactObstacle& o : env_.obstacles) {
    const std::string w = "obstacle '" + o.name + "'";
    if (!(o.half_extents.minCoeff() > 0.0) || !o.half_extents.allFinite())
      throw DomainError(w + ": half extents must be > 0");
    if (!o.I_r_IO.allFinite()) throw DomainError(w + ": centre is not finite");
    if (!o.C_IO.allFinite() || !(o.C_IO.transpose() * o.C_IO).isApprox(Matrix3::Identity(), 1e-9) ||
        !(o.C_IO.determinant() > 0.0))
      throw DomainError(w + ": orientation is not a rotation matrix");
    check_nonnegative(w + ": mu", o.mu);
    if (!(o.restitution >= 0.0 && o.restitution <= 1.0))
      throw DomainError(w + ": restitution must be in [0, 1], got " + format_number(o.restitution));
  }

  // a site touches a surface unless both are on one body or the surface names its partners
  auto named = [](const ContactSite& site, const std::vector<std::string>& names) {
    if (names.empty()) return true;
    for (const std::string& t : names)
      if (site.name == t || site.name.rfind(t + "_corner", 0) == 0) return true;
    return false;
  };
  auto add_pair = [&](int s, int plane, int obstacle, const std::string& surface, double mu,
                      double e, int body) {
    RigidContactPair p;
    p.name = sites_[s].name + "@" + surface;
    p.site = s;
    p.plane = plane;
    p.obstacle = obstacle;
    pairs_.push_back(p);
    mu_pair_.push_back(mu);
    e_pair_.push_back(e);
    surface_body_.push_back(body);
  };
  for (int s = 0; s < static_cast<int>(sites_.size()); ++s) {
    for (int j = 0; j < static_cast<int>(env_.planes.size()); ++j) {
      const ContactPlane& pl = env_.planes[j];
      if (sites_[s].body != plane_body_[j] && named(sites_[s], pl.touches))
        add_pair(s, j, -1, pl.name, pl.mu, pl.restitution, plane_body_[j]);
    }
    for (int j = 0; j < static_cast<int>(env_.obstacles.size()); ++j) {
      const ContactObstacle& o = env_.obstacles[j];
      if (named(sites_[s], o.touches)) add_pair(s, -1, j, o.name, o.mu, o.restitution, 0);
    }
  }
  const int np = static_cast<int>(pairs_.size()), nv = model.nv;
  M_factor_ = TreeFactorization(model);
  q_w_ = q_sub_ = Eigen::VectorXd::Zero(model.nq);
  u_w_ = du_free_ = u_f_ = u_plus_ = u_mid_ = Eigen::VectorXd::Zero(nv);
  J_all_ = Eigen::MatrixXd::Zero(3 * np, nv);
  gap_ = v_n_ = a_n_ = Eigen::VectorXd::Zero(np);
  J_ = Eigen::MatrixXd::Zero(3 * np, nv);
  Z_ = Eigen::MatrixXd::Zero(3 * np, nv);
  G_ = Eigen::MatrixXd::Zero(3 * np, 3 * np);
  c_ = mu_ = p_ = Eigen::VectorXd::Zero(3 * np);
  mu_ = Eigen::VectorXd::Zero(np);
  w_ = Eigen::VectorXd::Zero(nv);
  p_prev_ = P_sum_ = sigma_ = p_try_ = sigma_try_ = Eigen::VectorXd::Zero(3 * np);
  touching_.reserve(np);
  active_.assign(np, 0);
  persisting_.assign(np, 0);
  J6_ = J6b_ = Matrix6X::Zero(6, nv);
  u_corr_ = u_lock_ = Eigen::VectorXd::Zero(nv);
  mu_zero_ = Eigen::VectorXd::Zero(np);
  R_pair_.assign(np, Matrix3::Identity());
  B_r_BP_.assign(np, Vector3::Zero());
  b_r_bP_.assign(np, Vector3::Zero());
  solver_.reserve(np);
}

void RigidContactStepper::reset() {
  p_prev_.setZero();
  std::fill(persisting_.begin(), persisting_.end(), 0);
}

// Pair k's surface in world axes at the placements in data_: R_pair_[k] = [t1 t2 n] (a
// plane's rotated with its body; an obstacle's from the normal at the site), gap_[k] = the
// site's distance − r, the contact point P = centre − r n (returned).
Vector3 RigidContactStepper::surface_geometry(int k, const Vector3& centre) {
  const double r = sites_[pairs_[k].site].radius;
  Vector3 n;
  if (pairs_[k].obstacle >= 0) {
    const ContactObstacle& o = env_.obstacles[pairs_[k].obstacle];
    Vector3 n_O;
    gap_[k] = box_signed_distance(o.C_IO.transpose() * (centre - o.I_r_IO), o.half_extents, n_O) -
              r;
    n = o.C_IO * n_O;
    R_pair_[k] = contact_frame(n);
  } else {
    const ContactPlane& plane = env_.planes[pairs_[k].plane];
    const int b = surface_body_[k];
    Vector3 o = plane.I_r_IO;
    n = plane.I_n;
    R_pair_[k] = R_plane_[pairs_[k].plane];
    if (b > 0) {
      const Transform& T_b = data_.T_IB[b];
      n = T_b.C * n;
      o = T_b.act(o);
      R_pair_[k] = T_b.C * R_pair_[k];
    }
    gap_[k] = n.dot(centre - o) - r;
  }
  const Vector3 P = centre - r * n;
  pairs_[k].gap = gap_[k];
  pairs_[k].I_r_IP = P;
  return P;
}

// (1). With new_q, everything at q: M and its factor, the placements, the pairs' geometry
// and Jacobians; always the free acceleration u̇_f at (q, u) and v_n; a_n only for the pairs
// that are open (gap > ε_g: their time of impact), which needs the accelerations pass.
bool RigidContactStepper::kinematics(const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                                     const Eigen::VectorXd& tau, bool new_q) {
  const int np = static_cast<int>(pairs_.size());
  if (new_q) {
    crba(model_, data_, q);
    if (!M_factor_.compute(data_.M)) return false;
    forward_kinematics(model_, data_, q);
    update_joint_jacobians(model_, data_);
    for (int k = 0; k < np; ++k) {
      const ContactSite& s = sites_[pairs_[k].site];
      const int b = surface_body_[k];
      const Transform& T = data_.T_IB[s.body];
      const Vector3 P = surface_geometry(k, T.act(s.B_r_BS));
      B_r_BP_[k] = T.C.transpose() * (P - T.r);
      point_jacobian(model_, data_, s.body, B_r_BP_[k], ReferenceFrame::World, J6_);
      if (b > 0) {
        // relative to the plane's body: its material point at P
        const Transform& T_b = data_.T_IB[b];
        b_r_bP_[k] = T_b.C.transpose() * (P - T_b.r);
        point_jacobian(model_, data_, b, b_r_bP_[k], ReferenceFrame::World, J6b_);
        J6_.topRows<3>() -= J6b_.topRows<3>();
      }
      J_all_.middleRows<3>(3 * k).noalias() = R_pair_[k].transpose() * J6_.topRows<3>();
    }
  }
  nonlinear_effects(model_, data_, q, u);
  du_free_ = tau - data_.nle;
  M_factor_.solve_in_place(du_free_);
  bool open = false;
  for (int k = 0; k < np; ++k) {
    v_n_[k] = J_all_.row(3 * k + 2).dot(u);
    a_n_[k] = 0.0;
    open = open || gap_[k] > options_.contact_tolerance;
  }
  if (!open) return true;
  forward_kinematics(model_, data_, q, u, du_free_);
  for (int k = 0; k < np; ++k) {
    if (!(gap_[k] > options_.contact_tolerance)) continue;
    Vector3 a_rel = point_acceleration(model_, data_, sites_[pairs_[k].site].body, B_r_BP_[k]);
    const int b = surface_body_[k];
    if (b > 0) a_rel -= point_acceleration(model_, data_, b, b_r_bP_[k]);
    a_n_[k] = R_pair_[k].col(2).dot(a_rel);
  }
  return true;
}

// A pair touches when its gap is within ε_g or it would close within t_min; after
// options_.substep_merge sub-steps of this step, within the rest of it (`remaining`).
void RigidContactStepper::gather_touching(double h, double remaining) {
  touching_.clear();
  const double t_min = report_.substeps >= options_.substep_merge ? remaining
                                                                  : options_.event_resolution * h;
  for (int k = 0; k < static_cast<int>(pairs_.size()); ++k)
    if (gap_[k] <= options_.contact_tolerance ||
        time_of_impact(gap_[k], v_n_[k], a_n_[k], t_min) < t_min) {
      const int i = static_cast<int>(touching_.size());
      touching_.push_back(k);
      J_.middleRows<3>(3 * i) = J_all_.middleRows<3>(3 * k);
      mu_[i] = mu_pair_[k];
    }
}

bool RigidContactStepper::is_touching(int k) const {
  for (int i : touching_)
    if (i == k) return true;
  return false;
}

// (2), (4), (5): c_ holds J u_ref (+ biases) on entry; u_out = u_ref + M⁻¹ Jᵀ P
void RigidContactStepper::contact_solve(const Eigen::VectorXd& u_ref, Eigen::VectorXd& u_out,
                                        bool impact, double h) {
  const int n = static_cast<int>(touching_.size()), m = 3 * n;
  auto J = J_.topRows(m);
  auto Z = Z_.topRows(m);
  auto G = G_.topLeftCorner(m, m);
  M_factor_.delassus(J, Z, G);
  auto c = c_.head(m);
  c.noalias() = J * u_ref;
  for (int i = 0; i < n; ++i) {
    const int k = touching_[i];
    if (impact && !persisting_[k] && v_n_[k] < -options_.impact_velocity)
      c[3 * i + 2] += e_pair_[k] * v_n_[k];
  }
  auto p = p_.head(m);
  auto warm_start = [&] {
    for (int i = 0; i < n; ++i)
      p.segment<3>(3 * i) = impact ? Vector3::Zero()
                                   : Vector3(p_prev_.segment<3>(3 * touching_[i]));
  };
  warm_start();
  ContactAccuracy acc = solver_.solve(G, c, mu_.head(n), options_.solver, p);
  if (!acc.converged && options_.fallback) {
    // the other method from the same start (each fails on problems the other solves: ADMM
    // on some singular G, block Gauss–Seidel on strongly coupled blocks); keep the better
    p_try_.head(m) = p;
    FrictionalContactOptions other = options_.solver;
    other.method = other.method == ContactSolverMethod::Admm
                       ? ContactSolverMethod::ProjectedGaussSeidel
                       : ContactSolverMethod::Admm;
    warm_start();
    const ContactAccuracy second = solver_.solve(G, c, mu_.head(n), other, p);
    ++report_.fallbacks;
    if (second.residual <= acc.residual) {
      acc = second;
    } else {
      p = p_try_.head(m);  // σ below is then recomputed from p
    }
  }
  sigma_try_.head(m) = c;
  sigma_try_.head(m).noalias() += G * p;
  ContactAccuracy& worst = report_.accuracy;
  worst.signorini = std::max(worst.signorini, acc.signorini);
  worst.complementarity = std::max(worst.complementarity, acc.complementarity);
  worst.cone_violation = std::max(worst.cone_violation, acc.cone_violation);
  worst.dual_violation = std::max(worst.dual_violation, acc.dual_violation);
  worst.residual = std::max(worst.residual, acc.residual);
  worst.iterations = std::max(worst.iterations, acc.iterations);
  report_.converged = report_.converged && acc.converged;
  const auto sigma = sigma_try_.head(m);
  for (int i = 0; i < n; ++i) {
    const int k = touching_[i];
    const Vector3 p_i = p.segment<3>(3 * i);
    if (!impact) p_prev_.segment<3>(3 * k) = p_i;
    P_sum_.segment<3>(3 * k) += R_pair_[k] * p_i;
    sigma_.segment<3>(3 * k) = sigma.segment<3>(3 * i);
  }
  // u_out = u_ref + Bᵀ Zᵀ P
  w_.noalias() = Z.transpose() * p;
  M_factor_.apply_Bt(w_);
  u_out = u_ref + w_;
  if (!impact) position_correction(n, h);
}

// (7) Split-impulse position correction: pairs found inside their plane by more than ε_g (the
// motion's curvature within a sub-step) are moved out by a displacement h u_c that no
// velocity keeps (so no kinetic energy is injected and nothing bounces):
//   0 ≤ P_c ⊥ (G P_c)_n + (g + ε_g)/h ≥ 0  (frictionless, normal rows),  u_c = M⁻¹ Jᵀ P_c
void RigidContactStepper::position_correction(int n, double h) {
  u_corr_.setZero();
  bool any = false;
  for (int i = 0; i < n; ++i) any = any || gap_[touching_[i]] < -options_.contact_tolerance;
  if (!any) return;
  const int m = 3 * n;
  auto c = c_.head(m);
  c.setZero();
  for (int i = 0; i < n; ++i)
    c[3 * i + 2] = std::min(0.0, gap_[touching_[i]] + options_.contact_tolerance) / h;
  auto p = p_.head(m);
  p.setZero();
  mu_zero_.head(n).setZero();
  solver_.solve(G_.topLeftCorner(m, m), c, mu_zero_.head(n), options_.solver, p);
  u_corr_.noalias() = Z_.topRows(m).transpose() * p;
  M_factor_.apply_Bt(u_corr_);
  ++report_.corrections;
}

bool RigidContactStepper::step(Eigen::VectorXd& q, Eigen::VectorXd& u, const Eigen::VectorXd& tau,
                               double h) {
  check_vector("time stepping: q", q, model_.nq);
  check_vector("time stepping: u", u, model_.nv);
  check_vector("time stepping: tau", tau, model_.nv);
  if (!(h > 0.0) || !std::isfinite(h))
    throw DomainError("time stepping: the step h must be a finite value > 0, got " +
                      format_number(h));
  report_ = TimeStepReport();
  P_sum_.setZero();
  std::fill(active_.begin(), active_.end(), 0);
  q_w_ = q;
  u_w_ = u;
  double remaining = h;
  int events = 0;
  bool impacted_here = false;  // one impact event per configuration: a solve that stops
                               // short of its tolerance does not trigger another
  while (remaining > 0.0) {
    if (++events > options_.max_events) return false;
    if (!kinematics(q_w_, u_w_, tau, !impacted_here))
      return false;   // q is the same after an impact
    if (events == 1)  // E⁻ of (8): T = ½ uᵀ M u, U_g at the placements of the kinematics
      energy_start_ = 0.5 * u_w_.dot(data_.M * u_w_) + potential_energy(model_, data_);
    gather_touching(h, remaining);
    bool impact = false;
    for (int k : touching_) impact = impact || v_n_[k] < -options_.impact_velocity;
    if (impact && !impacted_here) {
      u_plus_ = u_w_;
      contact_solve(u_plus_, u_w_, true, 0.0);
      ++report_.impacts;
      impacted_here = true;
      continue;  // the dynamics at the new velocity
    }
    impacted_here = false;
    double t = remaining;
    for (int k = 0; k < static_cast<int>(pairs_.size()); ++k)
      if (!is_touching(k)) t = time_of_impact(gap_[k], v_n_[k], a_n_[k], t);
    // a closing pair that lands within rounding of the step end ends the step
    if (remaining - t < 1e-12 * h) t = remaining;
    u_f_ = u_w_ + t * du_free_;
    std::fill(active_.begin(), active_.end(), 0);
    if (touching_.empty()) {
      u_plus_ = u_f_;
    } else {
      contact_solve(u_f_, u_plus_, false, h);
      for (int k : touching_) active_[k] = 1;
    }
    // (6), plus the split-impulse displacement h u_c of (7)
    u_mid_ = 0.5 * (u_w_ + u_plus_);
    if (!touching_.empty()) u_mid_ += (h / t) * u_corr_;
    q_sub_ = q_w_;  // (8) may redo the last sub-step's positions
    t_sub_ = t;
    work_sub_ = t * tau.dot(u_mid_);
    integrate_into(model_, q_w_, u_mid_, t, q_w_);
    report_.work += work_sub_;
    u_w_ = u_plus_;
    remaining -= t;
    ++report_.substeps;
  }
  bound_energy(tau, h);  // leaves data_'s placements at q_w_
  q = q_w_;
  u = u_w_;
  finish(h);
  return true;
}

void RigidContactStepper::finish(double h) {
  update_gaps();
  report_.active = 0;
  for (int k = 0; k < static_cast<int>(pairs_.size()); ++k) {
    RigidContactPair& p = pairs_[k];
    const double mu = mu_pair_[k];
    const Vector3 n = R_pair_[k].col(2);
    p.active = active_[k] != 0;
    report_.active += p.active;
    p.I_F = P_sum_.segment<3>(3 * k) / h;
    p.normal_force = n.dot(p.I_F);
    const double F_t = (p.I_F - p.normal_force * n).norm();
    p.cone_usage = p.normal_force > 0.0 && mu > 0.0 ? F_t / (mu * p.normal_force) : 0.0;
    p.sliding = p.active && p.normal_force > 0.0 &&
                sigma_.segment<2>(3 * k).norm() > options_.impact_velocity;
    if (!p.active) p_prev_.segment<3>(3 * k).setZero();
    persisting_[k] = p.active;
    report_.penetration = std::max(report_.penetration, -p.gap);
  }
}

// (8) on (q_w_, u_w_), the state at the end of the step. A last sub-step whose trapezoid lifts
// more potential energy than the budget holds (a contact that stops a motion within it: the
// mean velocity keeps half the stopped one) takes its positions from the end velocity instead
// (Moreau–Jean θ = 1), and without its split-impulse correction if that lift alone is over
// the budget (the pair stays in by its depth, ≤ what it was). Then the excess of E⁺ = T + U over E⁻ + τᵀ Δq comes out of T. u_lock,
// the rigid motion of the whole robot with u⁺'s centroidal momentum, is M-orthogonal to every
// motion of zero momentum (u_lockᵀ M w = (A w)ᵀ V = 0), so T = T_lock + T(u⁺ − u_lock).
void RigidContactStepper::bound_energy(const Eigen::VectorXd& tau, double h) {
  const Eigen::VectorXd& q = q_w_;
  Eigen::VectorXd& u = u_w_;
  double T = kinetic_energy(model_, data_, q, u);  // FK(q, u)
  double U = potential_energy(model_, data_);
  double budget = energy_start_ + report_.work;
  const auto tolerance = [&] { return 1e-12 * (std::abs(budget) + std::abs(U) + T); };
  report_.energy = T + U;
  if (!options_.energy_bound) return;
  // the last sub-step again from its start with the end velocity (and without its
  // split-impulse lift, if that alone is what exceeds the budget)
  auto redo_last_substep = [&](bool correction) {
    u_mid_ = u;
    if (correction) u_mid_ += (h / t_sub_) * u_corr_;
    integrate_into(model_, q_sub_, u_mid_, t_sub_, q_w_);
    const double work = t_sub_ * tau.dot(u_mid_);
    report_.work += work - work_sub_;
    work_sub_ = work;
    budget = energy_start_ + report_.work;
    T = kinetic_energy(model_, data_, q, u);
    U = potential_energy(model_, data_);
    report_.energy = T + U;
  };
  const bool corrected = !touching_.empty() && u_corr_.any();
  if (U - budget > tolerance() && report_.substeps > 0) {
    redo_last_substep(corrected);
    report_.end_velocity_positions = true;
    if (corrected && U - budget > tolerance()) {
      redo_last_substep(false);
      --report_.corrections;
      report_.correction_withheld = true;
    }
  }
  const double excess = T + U - budget;
  if (!(excess > tolerance()) || !(T > 0.0)) return;
  const double T_target = std::max(0.0, T - excess);
  bool in_contact = false;
  for (char a : active_) in_contact = in_contact || a != 0;
  if (!in_contact && model_.floating_base) {
    const Matrix6X& A = centroidal_momentum_matrix(model_, data_, q);
    const Vector6 h_G = A * u;
    u_lock_.setZero();
    u_lock_.head<6>() = A.leftCols<6>().partialPivLu().solve(h_G);
    const double T_lock = kinetic_energy(model_, data_, q, u_lock_);
    const double T_rel = T - T_lock;
    if (T_rel > 0.0 && T_target >= T_lock) {
      const double beta = std::sqrt((T_target - T_lock) / T_rel);
      u = u_lock_ + beta * (u - u_lock_);
      report_.energy_removed = excess;
      report_.energy = budget;
      return;
    }
  }
  u *= std::sqrt(T_target / T);  // J u⁺ keeps its signs and its cone
  report_.energy_removed = T - T_target;
  report_.energy = T_target + U;
}

void RigidContactStepper::update_gaps() {
  for (int k = 0; k < static_cast<int>(pairs_.size()); ++k) {
    const ContactSite& s = sites_[pairs_[k].site];
    surface_geometry(k, data_.T_IB[s.body].act(s.B_r_BS));
  }
}

void RigidContactStepper::observe(const Eigen::VectorXd& q) {
  forward_kinematics(model_, data_, q);
  update_gaps();
}

}  // namespace rodyn
