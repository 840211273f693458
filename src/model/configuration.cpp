#include "rodyn/model/configuration.hpp"

#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/math/quaternion.hpp"
#include "rodyn/math/skew.hpp"

namespace rodyn {

namespace {


Quaternion quat_at(const Eigen::Ref<const Eigen::VectorXd>& q, int i) {
  return Quaternion(q[i], q[i + 1], q[i + 2], q[i + 3]);
}

void put_quat(Eigen::VectorXd& q, int i, const Quaternion& x) { q.segment<4>(i) = x.wxyz(); }

// exp of a pure quaternion (0, φ/2): rotation by the vector φ.
Quaternion exp_rotation(const Vector3& phi) {
  const double th = phi.norm();
  const double half = 0.5 * th;
  // sin(θ/2)/θ with its Taylor series near 0: ½ − θ²/48 + θ⁴/3840
  const double k = th < 1e-4 ? 0.5 - th * th / 48.0 + th * th * th * th / 3840.0
                             : std::sin(half) / th;
  return Quaternion(std::cos(half), k * phi);
}

// Rotation vector of a unit quaternion (shortest: w ≥ 0).
Vector3 log_rotation(Quaternion x) {
  if (x.w() < 0.0) x = Quaternion(Vector4(-x.wxyz()));
  const double s = x.vec().norm();
  const double th = 2.0 * std::atan2(s, x.w());
  // θ / sin(θ/2) with its series near 0: 2 + θ²/12
  const double k = s < 1e-8 ? 2.0 + th * th / 12.0 : th / s;
  return k * x.vec();
}

}  // namespace

void check_configuration(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const char* what) {
  check_vector(what, q, model.nq);
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] != JointType::FreeFlyer) continue;
    const double n = q.segment<4>(model.idx_q[i] + 3).norm();
    if (std::abs(n - 1.0) > kQuaternionNormTolerance)
      throw DomainError(std::string(what) + ": quaternion of joint '" + model.joint_name[i] +
                        "' has norm " + std::to_string(n) + " (expected 1 within " +
                        std::to_string(kQuaternionNormTolerance) + ")");
  }
}

Eigen::VectorXd neutral(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i];
    if (model.joint_type[i] == JointType::FreeFlyer) q[iq + 3] = 1.0;
    else
      q[iq] =
          std::min(std::max(0.0, model.lower_position_limit[iq]), model.upper_position_limit[iq]);
  }
  return q;
}

Eigen::VectorXd random_configuration(const Model& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.nq);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto sample = [&](double lo, double hi, double flo, double fhi) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo >= hi) {
      lo = flo;
      hi = fhi;
    }
    return lo + (hi - lo) * unit(rng);
  };
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i];
    switch (model.joint_type[i]) {
      case JointType::FreeFlyer: {
        for (int k = 0; k < 3; ++k)
          q[iq + k] = sample(model.lower_position_limit[iq + k], model.upper_position_limit[iq + k],
                             -1.0, 1.0);
        // Uniform on SO(3) (Shoemake 1992).
        const double u1 = unit(rng), u2 = unit(rng), u3 = unit(rng);
        const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        Quaternion x(a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2),
                     b * std::sin(2 * kPi * u3), b * std::cos(2 * kPi * u3));
        put_quat(q, iq + 3, x.normalized());
        break;
      }
      case JointType::Prismatic:
        q[iq] = sample(model.lower_position_limit[iq], model.upper_position_limit[iq], -1.0, 1.0);
        break;
      case JointType::Revolute:
      case JointType::Continuous:
        q[iq] = sample(model.lower_position_limit[iq], model.upper_position_limit[iq], -kPi, kPi);
        break;
    }
  }
  return q;
}

Eigen::VectorXd random_configuration(const Model& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return random_configuration(model, rng);
}

Eigen::VectorXd integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& u, double dt) {
  check_configuration(model, q, "q");
  check_vector("u", u, model.nv);
  if (!std::isfinite(dt)) throw DomainError("dt: non-finite value");
  Eigen::VectorXd out = q;
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::FreeFlyer) {
      out.segment<3>(iq) += dt * u.segment<3>(iv);
      const Quaternion x = quat_at(q, iq + 3).normalized();
      put_quat(out, iq + 3, (x * exp_rotation(dt * u.segment<3>(iv + 3))).normalized());
    } else {
      out[iq] += dt * u[iv];
    }
  }
  return out;
}

Eigen::VectorXd difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1) {
  check_configuration(model, q0, "q0");
  check_configuration(model, q1, "q1");
  Eigen::VectorXd u(model.nv);
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::FreeFlyer) {
      u.segment<3>(iv) = q1.segment<3>(iq) - q0.segment<3>(iq);
      const Quaternion x0 = quat_at(q0, iq + 3).normalized(), x1 = quat_at(q1, iq + 3).normalized();
      u.segment<3>(iv + 3) = log_rotation(x0.conjugate() * x1);
    } else {
      u[iv] = q1[iq] - q0[iq];
    }
  }
  return u;
}

Eigen::VectorXd normalize(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_size("q", q.size(), model.nq);
  check_finite("q", q);
  Eigen::VectorXd out = q;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] != JointType::FreeFlyer) continue;
    const int iq = model.idx_q[i] + 3;
    const double n = q.segment<4>(iq).norm();
    if (!(n > 1e-12))
      throw DomainError("q: quaternion of joint '" + model.joint_name[i] + "' is zero");
    out.segment<4>(iq) /= n;
  }
  return out;
}

namespace {
// H(ξ) = [−ξ̌  ξ₀I − S(ξ̌)] (3×4), B_ω = 2 H(ξ) ξ̇.
Eigen::Matrix<double, 3, 4> H_body(const Quaternion& x) {
  Eigen::Matrix<double, 3, 4> H;
  H.col(0) = -x.vec();
  H.rightCols<3>() = x.w() * Matrix3::Identity() - skew(x.vec());
  return H;
}
}  // namespace

Eigen::MatrixXd E_fb(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_configuration(model, q, "q");
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(model.nv, model.nq);
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::FreeFlyer) {
      E.block<3, 3>(iv, iq).setIdentity();
      E.block<3, 4>(iv + 3, iq + 3) = 2.0 * H_body(quat_at(q, iq + 3).normalized());
    } else {
      E(iv, iq) = 1.0;
    }
  }
  return E;
}

Eigen::MatrixXd E_fb_inverse(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_configuration(model, q, "q");
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(model.nq, model.nv);
  for (int i = 1; i < model.nbodies; ++i) {
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    if (model.joint_type[i] == JointType::FreeFlyer) {
      E.block<3, 3>(iq, iv).setIdentity();
      E.block<4, 3>(iq + 3, iv + 3) = 0.5 * H_body(quat_at(q, iq + 3).normalized()).transpose();
    } else {
      E(iq, iv) = 1.0;
    }
  }
  return E;
}

Eigen::VectorXd clamp_to_limits(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  check_size("q", q.size(), model.nq);
  Eigen::VectorXd out = q;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] == JointType::FreeFlyer) continue;
    const int iq = model.idx_q[i];
    out[iq] =
        std::min(std::max(out[iq], model.lower_position_limit[iq]), model.upper_position_limit[iq]);
  }
  return out;
}

}  // namespace rodyn
