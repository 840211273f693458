#include "rodyn/sim/integrator.hpp"

#include <algorithm>
#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/model/configuration.hpp"

namespace rodyn {

// Symbols: h step, ⊕ manifold integrate, Θ tangent offset at qₙ, K tangent rate, L = u̇.
// The schemes, their derivations and properties are documented in docs/sim.md; RKMK4 follows
// [Munthe-Kaas 1998] with the right-trivialized dexp⁻¹ of SO(3) (J_r⁻¹, [Sola 2017 (144)]).

const char* to_string(IntegratorType type) {
  switch (type) {
    case IntegratorType::ExplicitEuler: return "explicit_euler";
    case IntegratorType::SemiImplicitEuler: return "semi_implicit_euler";
    case IntegratorType::RK4: return "rk4";
    case IntegratorType::ImplicitEuler: return "implicit_euler";
    case IntegratorType::Variational: return "variational";
  }
  return "?";
}

IntegratorType parse_integrator(const std::string& name) {
  if (name == "explicit_euler" || name == "euler") return IntegratorType::ExplicitEuler;
  if (name == "semi_implicit_euler") return IntegratorType::SemiImplicitEuler;
  if (name == "rk4") return IntegratorType::RK4;
  if (name == "implicit_euler") return IntegratorType::ImplicitEuler;
  if (name == "variational" || name == "symplectic" || name == "symplectic_euler" ||
      name == "variational_euler")
    return IntegratorType::Variational;
  throw NameError("unknown integrator '" + name +
                  "' (known: explicit_euler, semi_implicit_euler, rk4, implicit_euler, "
                  "variational)");
}

void SecondOrderSystem::mass_matrix(const Eigen::VectorXd&, Eigen::MatrixXd&) {
  throw StateError(
      "this SecondOrderSystem does not provide mass_matrix(), which the "
      "variational integrator needs");
}

void SecondOrderSystem::variational_force(const Eigen::VectorXd&, const Eigen::VectorXd&,
                                          Eigen::VectorXd&, Eigen::MatrixXd*) {
  throw StateError(
      "this SecondOrderSystem does not provide variational_force(), which the "
      "variational integrator needs");
}

namespace {

// exp of the rotation vector φ as a unit quaternion (series near 0).
Quaternion exp_rotation(const Vector3& phi) {
  const double th = phi.norm();
  // sin(θ/2)/θ with its Taylor series near 0: ½ − θ²/48 + θ⁴/3840
  const double k = th < 1e-4 ? 0.5 - th * th / 48.0 + th * th * th * th / 3840.0
                             : std::sin(0.5 * th) / th;
  return Quaternion(std::cos(0.5 * th), k * phi);
}

// θ̇ = J_r⁻¹(θ) ω:  J_r⁻¹ = I + ½ S(θ) + c(θ) S(θ)²,  c = 1/θ² − (1 + cos θ)/(2 θ sin θ)
// (c → 1/12 + θ²/720 near 0).
Vector3 dexp_inv_right(const Vector3& theta, const Vector3& omega) {
  const double th = theta.norm();
  const double c = th < 1e-3 ? 1.0 / 12.0 + th * th / 720.0
                             : 1.0 / (th * th) - (1.0 + std::cos(th)) / (2.0 * th * std::sin(th));
  const Vector3 t_w = theta.cross(omega);
  return omega + 0.5 * t_w + c * theta.cross(t_w);
}

// K = dexp⁻¹(Θ) u: identity except for the free-flyer rotation block.
void tangent_rate(const Model& model, const Eigen::VectorXd& theta, const Eigen::VectorXd& u,
                  Eigen::VectorXd& K) {
  K = u;
  if (!model.floating_base) return;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] != JointType::FreeFlyer) continue;
    const int iv = model.idx_v[i];
    K.segment<3>(iv + 3) = dexp_inv_right(theta.segment<3>(iv + 3), u.segment<3>(iv + 3));
  }
}

// q ⊕ v·dt into q_out (q_out may alias q), integrate_into without its argument checks: the
// integrators call it with the workspace and state vectors, sized from the model.
void integrate_into_unchecked(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                              Eigen::Ref<Eigen::VectorXd> q_out) {
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::FreeFlyer) {
      q_out.segment<3>(iq) = q.segment<3>(iq) + dt * v.segment<3>(iv);
      const Quaternion x(q[iq + 3], q[iq + 4], q[iq + 5], q[iq + 6]);
      const Quaternion y = (x * exp_rotation(dt * v.segment<3>(iv + 3))).normalized();
      q_out.segment<4>(iq + 3) = y.wxyz();
    } else {
      q_out[iq] = q[iq] + dt * v[iv];
    }
  }
}

// Symplectic Euler (B) of H(q, p) with discrete Lagrange–d'Alembert forcing (docs/sim.md):
//   p = M(qₙ) uₙ                                                           (1)
//   M(qₙ) u⁺ = p + h f(qₙ, u⁺),  f = τ + τ_p − g + Cᵀu                    (2)
//   (M − hD) Δ = p + h f(qₙ, u⁺) − M u⁺,  u⁺ ← u⁺ + Δ                     (3)
//   qₙ₊₁ = qₙ + h u⁺,  pₙ₊₁ = M(qₙ) u⁺,  uₙ₊₁ = M(qₙ₊₁)⁻¹ pₙ₊₁             (4)
// Ref: [Hairer, Lubich, Wanner 2006, VI.3 Thm 3.3], [Marsden & West 2001, §3.2].
bool variational_step(const Model& model, SecondOrderSystem& system, IntegratorWorkspace& ws,
                      double h, Eigen::VectorXd& q, Eigen::VectorXd& u) {
  if (model.floating_base)
    throw DomainError("integrator 'variational': model '" + model.name +
                      "' has a floating base; the variational scheme is implemented for "
                      "fixed-base models (q in R^n) only — use rk4 or semi_implicit_euler");
  ws.iterations = 0;
  ws.converged = false;
  // (1)
  system.mass_matrix(q, ws.M);
  ws.p.noalias() = ws.M * u;
  // (3) with the quasi-Newton matrix M − hD at (qₙ, uₙ), from u⁺₀ = uₙ
  system.variational_force(q, u, ws.f, &ws.D);
  ws.A = ws.M;
  ws.A.noalias() -= h * ws.D;
  ws.ldlt.compute(ws.A);
  if (ws.ldlt.info() != Eigen::Success || !ws.ldlt.isPositive()) return false;
  Eigen::VectorXd& u_plus = ws.u_stage;
  u_plus = u;
  for (int it = 1; it <= kVariationalMaxIterations; ++it) {
    ws.iterations = it;
    // residual of (2): r = p + h f(qₙ, u⁺) − M u⁺ (= h f exactly at u⁺₀ = uₙ, p = M uₙ)
    if (it == 1) {
      ws.r = h * ws.f;
    } else {
      ws.r = ws.p;
      ws.r.noalias() += h * ws.f;
      ws.r.noalias() -= ws.M * u_plus;
    }
    ws.ldlt.solveInPlace(ws.r);
    u_plus += ws.r;
    if (ws.r.lpNorm<Eigen::Infinity>() <=
        kVariationalTolerance * std::max(1.0, u_plus.lpNorm<Eigen::Infinity>())) {
      ws.converged = true;
      break;
    }
    system.variational_force(q, u_plus, ws.f, nullptr);
  }
  if (!ws.converged) return false;
  // (4)
  ws.p.noalias() = ws.M * u_plus;
  integrate_into_unchecked(model, q, u_plus, h, ws.q_stage);
  system.mass_matrix(ws.q_stage, ws.M);
  ws.ldlt.compute(ws.M);
  if (ws.ldlt.info() != Eigen::Success || !ws.ldlt.isPositive()) {
    ws.converged = false;
    return false;
  }
  q = ws.q_stage;
  u = ws.p;
  ws.ldlt.solveInPlace(u);
  return true;
}

}  // namespace

void integrate_into(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                    Eigen::Ref<Eigen::VectorXd> q_out) {
  check_configuration(model, q, "q");
  check_vector("v", v, model.nv);
  check_size("q_out", q_out.size(), model.nq);
  if (!std::isfinite(dt)) throw DomainError("dt: non-finite value");
  integrate_into_unchecked(model, q, v, dt, q_out);
}

IntegratorWorkspace::IntegratorWorkspace(const Model& model)
    : q_stage(model.nq),
      u_stage(model.nv),
      theta(model.nv),
      K1(model.nv),
      K2(model.nv),
      K3(model.nv),
      K4(model.nv),
      L1(model.nv),
      L2(model.nv),
      L3(model.nv),
      L4(model.nv),
      A(model.nv, model.nv),
      r(model.nv),
      ldlt(model.nv),
      M(model.nv, model.nv),
      D(model.nv, model.nv),
      p(model.nv),
      f(model.nv) {
  // one factorization at construction so that every buffer of the LDLT has its final size
  A.setIdentity();
  ldlt.compute(A);
}

bool integrator_step(IntegratorType type, const Model& model, SecondOrderSystem& system,
                     IntegratorWorkspace& ws, double h, Eigen::VectorXd& q, Eigen::VectorXd& u) {
  switch (type) {
    case IntegratorType::ExplicitEuler: {
      // q⁺ = q ⊕ h u,  u⁺ = u + h f(q,u)
      system.acceleration(q, u, ws.L1);
      integrate_into_unchecked(model, q, u, h, q);
      u.noalias() += h * ws.L1;
      return true;
    }
    case IntegratorType::SemiImplicitEuler: {
      // u⁺ = u + h f(q,u),  q⁺ = q ⊕ h u⁺
      system.acceleration(q, u, ws.L1);
      u.noalias() += h * ws.L1;
      integrate_into_unchecked(model, q, u, h, q);
      return true;
    }
    case IntegratorType::RK4: {
      // stage 1
      ws.K1 = u;
      system.acceleration(q, u, ws.L1);
      // stage 2: Θ₂ = h/2 K₁, u₂ = u + h/2 L₁
      ws.theta = 0.5 * h * ws.K1;
      ws.u_stage = u + 0.5 * h * ws.L1;
      integrate_into_unchecked(model, q, ws.theta, 1.0, ws.q_stage);
      tangent_rate(model, ws.theta, ws.u_stage, ws.K2);
      system.acceleration(ws.q_stage, ws.u_stage, ws.L2);
      // stage 3: Θ₃ = h/2 K₂, u₃ = u + h/2 L₂
      ws.theta = 0.5 * h * ws.K2;
      ws.u_stage = u + 0.5 * h * ws.L2;
      integrate_into_unchecked(model, q, ws.theta, 1.0, ws.q_stage);
      tangent_rate(model, ws.theta, ws.u_stage, ws.K3);
      system.acceleration(ws.q_stage, ws.u_stage, ws.L3);
      // stage 4: Θ₄ = h K₃, u₄ = u + h L₃
      ws.theta = h * ws.K3;
      ws.u_stage = u + h * ws.L3;
      integrate_into_unchecked(model, q, ws.theta, 1.0, ws.q_stage);
      tangent_rate(model, ws.theta, ws.u_stage, ws.K4);
      system.acceleration(ws.q_stage, ws.u_stage, ws.L4);
      // update
      ws.theta = (h / 6.0) * (ws.K1 + 2.0 * ws.K2 + 2.0 * ws.K3 + ws.K4);
      integrate_into_unchecked(model, q, ws.theta, 1.0, q);
      u.noalias() += (h / 6.0) * (ws.L1 + 2.0 * ws.L2 + 2.0 * ws.L3 + ws.L4);
      return true;
    }
    case IntegratorType::ImplicitEuler: {
      // (M − hD − h²K) Δu = h (τ + τ_p − b − g + h K u),  u⁺ = u + Δu,  q⁺ = q ⊕ h u⁺
      system.implicit_system(q, u, h, ws.A, ws.r);
      ws.ldlt.compute(ws.A);
      if (ws.ldlt.info() != Eigen::Success || !ws.ldlt.isPositive()) return false;
      ws.ldlt.solveInPlace(ws.r);
      u += ws.r;
      integrate_into_unchecked(model, q, u, h, q);
      return true;
    }
    case IntegratorType::Variational: return variational_step(model, system, ws, h, q, u);
  }
  return true;
}

}  // namespace rodyn
