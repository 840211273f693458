#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "rodyn/io/fixed_wing_file.hpp"
#include "rodyn/aerial/fixed_wing/aero.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/math/angle.hpp"
#include "rodyn/io/config_node.hpp"

namespace rodyn {
namespace {

const std::string kAerosonde = std::string(RODYN_SOURCE_DIR) + "/data/vehicles/aerosonde.yaml";

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The YAML text with the first line containing `needle` replaced by `repl`.
std::string edit_line(const std::string& text, const std::string& needle, const std::string& repl) {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  const std::size_t bol = text.rfind('\n', at) + 1, eol = text.find('\n', at);
  return text.substr(0, bol) + repl + text.substr(eol);
}

template <class Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FixedWingModel, PresetEqualsShippedYamlFile) {
  const FixedWing p = fixed_wing_preset("aerosonde");
  const FixedWing y = load_fixed_wing(kAerosonde);
  EXPECT_EQ(y.name, "aerosonde");
  const double a[] = {p.mass, p.Jx, p.Jy, p.Jz, p.Jxz, p.S, p.b, p.c, p.e, p.AR, p.C_L_alpha,
                      p.C_m_q, p.C_n_delta_r, p.K_V, p.K_Q, p.V_max, p.R_motor, p.i0, p.M,
                      p.alpha0, p.Gamma.G1, p.Gamma.G8};
  const double b[] = {y.mass, y.Jx, y.Jy, y.Jz, y.Jxz, y.S, y.b, y.c, y.e, y.AR, y.C_L_alpha,
                      y.C_m_q, y.C_n_delta_r, y.K_V, y.K_Q, y.V_max, y.R_motor, y.i0, y.M,
                      y.alpha0, y.Gamma.G1, y.Gamma.G8};
  for (std::size_t i = 0; i < sizeof(a) / sizeof(a[0]); ++i) EXPECT_EQ(a[i], b[i]) << i;
  EXPECT_EQ((p.C_T - y.C_T).norm(), 0.0);
  EXPECT_EQ((p.C_Q - y.C_Q).norm(), 0.0);
  // units: K_V = 60/(2π·145) V·s/rad, V_max = 12 cells × 3.7 V
  EXPECT_NEAR(p.K_V, 60.0 / (2.0 * kPi * 145.0), 1e-17);
  EXPECT_NEAR(p.K_V, 0.0658572, 1e-7);
  EXPECT_DOUBLE_EQ(p.V_max, 44.4);
  EXPECT_NEAR(p.AR, 2.8956 * 2.8956 / 0.55, 1e-12);
}

TEST(FixedWingModel, GammaConstantsSolveTheRigidBodyEquation) {
  // Γ form of ṗ, q̇, ṙ equals J⁻¹(M − ω × Jω) with J = [Jx 0 −Jxz; 0 Jy 0; −Jxz 0 Jz].
  const FixedWing a = fixed_wing_preset("aerosonde");
  Matrix3 J;
  J << a.Jx, 0, -a.Jxz, 0, a.Jy, 0, -a.Jxz, 0, a.Jz;
  const Vector3 w(0.3, -0.7, 1.1), M(2.0, -1.5, 0.4);
  const Vector3 ref = J.inverse() * (M - w.cross(J * w));
  const FixedWingGamma& G = a.Gamma;
  const double p = w[0], q = w[1], r = w[2];
  const Vector3 got(G.G1 * p * q - G.G2 * q * r + G.G3 * M[0] + G.G4 * M[2],
                    G.G5 * p * r - G.G6 * (p * p - r * r) + M[1] / a.Jy,
                    G.G7 * p * q - G.G1 * q * r + G.G4 * M[0] + G.G8 * M[2]);
  EXPECT_LT((got - ref).norm(), 1e-14);
}

TEST(FixedWingModel, UnknownPresetThrowsNameErrorListingKnownNames) {
  const std::string msg = error_of([] { fixed_wing_preset("cessna"); });
  EXPECT_NE(msg.find("cessna"), std::string::npos) << msg;
  EXPECT_NE(msg.find("aerosonde"), std::string::npos) << msg;
  EXPECT_THROW(fixed_wing_preset("cessna"), NameError);
}

TEST(FixedWingModel, MissingYamlFieldThrowsParseErrorNamingFileLineAndField) {
  const std::string text = edit_line(read_file(kAerosonde), "C_m_alpha:", "");
  EXPECT_THROW(fixed_wing_from_yaml(parse_yaml(text, "aerosonde.yaml")), ParseError);
  const std::string msg = error_of([&] { fixed_wing_from_yaml(parse_yaml(text, "aerosonde.yaml")); });
  EXPECT_NE(msg.find("aerosonde.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("longitudinal.C_m_alpha"), std::string::npos) << msg;
}

TEST(FixedWingModel, UnknownOrNonNumericYamlFieldThrowsParseError) {
  const std::string base = read_file(kAerosonde);
  const std::string typo = edit_line(base, "C_n_p:", "  C_n_pp: 0.069");
  std::string msg = error_of([&] { fixed_wing_from_yaml(parse_yaml(typo, "a.yaml")); });
  EXPECT_NE(msg.find("C_n_pp"), std::string::npos) << msg;
  const std::string word = edit_line(base, "span:", "  span: wide");
  EXPECT_THROW(fixed_wing_from_yaml(parse_yaml(word, "a.yaml")), ParseError);
  msg = error_of([&] { fixed_wing_from_yaml(parse_yaml(word, "a.yaml")); });
  EXPECT_NE(msg.find("geometry.span"), std::string::npos) << msg;
  EXPECT_THROW(load_fixed_wing("/nonexistent/aircraft.yaml"), ParseError);
}

TEST(FixedWingModel, NegativeMassInYamlThrowsDomainErrorNamingMass) {
  const std::string text = edit_line(read_file(kAerosonde), "mass:", "mass: -11.0");
  EXPECT_THROW(fixed_wing_from_yaml(parse_yaml(text, "a.yaml")), DomainError);
  const std::string msg = error_of([&] { fixed_wing_from_yaml(parse_yaml(text, "a.yaml")); });
  EXPECT_NE(msg.find("mass = -11"), std::string::npos) << msg;
}

TEST(FixedWingModel, NonPhysicalValuesThrowDomainErrorNamingTheField) {
  struct Case {
    const char* field;
    void (*edit)(FixedWing&);
  };
  const Case cases[] = {
      {"inertia.Jxz", [](FixedWing& a) { a.Jxz = 1.5; }},  // Jx Jz < Jxz²
      {"inertia.Jy", [](FixedWing& a) { a.Jy = 5.0; }},    // triangle inequality
      {"geometry.span", [](FixedWing& a) { a.b = 0.0; }},
      {"geometry.chord", [](FixedWing& a) { a.c = std::nan(""); }},
      {"propulsion.motor_resistance", [](FixedWing& a) { a.R_motor = -1.0; }},
      {"limits.delta_t_max", [](FixedWing& a) { a.delta_t_max = -0.5; }},
  };
  for (const Case& c : cases) {
    FixedWing a = fixed_wing_preset("aerosonde");
    c.edit(a);
    const std::string msg = error_of([&] { finalize_fixed_wing(a); });
    EXPECT_NE(msg.find(c.field), std::string::npos) << c.field << ": " << msg;
    EXPECT_THROW(finalize_fixed_wing(a), DomainError);
  }
  FixedWing stale = fixed_wing_preset("aerosonde");
  stale.S = 0.6;  // AR not recomputed
  EXPECT_THROW(check_fixed_wing(stale), DomainError);
}

TEST(FixedWingAero, LiftCurveIsContinuousThroughStall) {
  // Sampled every 1e-5 rad over ±π/2: a continuous C_L has jumps ≤ max|dC_L/dα|·Δα; the
  // blend's slope peaks at ±α0 (σ' = M/4 times the linear/flat-plate gap): measured 2.8e-4
  // (28 per rad), so 4e-4 bounds it, while a step of even 0.01 in C_L would fail.
  const FixedWing a = fixed_wing_preset("aerosonde");
  const double h = 1e-5;
  double max_jump = 0.0, prev = lift_coefficient(a, -kPi / 2);
  for (double al = -kPi / 2 + h; al <= kPi / 2; al += h) {
    const double cl = lift_coefficient(a, al);
    ASSERT_TRUE(std::isfinite(cl));
    max_jump = std::max(max_jump, std::abs(cl - prev));
    prev = cl;
  }
  EXPECT_LT(max_jump, 4e-4);
  // across α0 itself, from both sides at 1e-12: the values agree to 1e-10
  EXPECT_NEAR(lift_coefficient(a, a.alpha0 - 1e-12), lift_coefficient(a, a.alpha0 + 1e-12), 1e-10);
  EXPECT_NEAR(lift_coefficient(a, -1e-13), lift_coefficient(a, 1e-13), 1e-11);
  // σ(α0) = ½ − tiny: the blend is half way at the stall angle
  EXPECT_NEAR(stall_blending(a, a.alpha0), 0.5, 1e-9);
}

TEST(FixedWingAero, LiftEqualsLinearModelAtSmallAlphaAndFlatPlateDeepInStall) {
  const FixedWing a = fixed_wing_preset("aerosonde");
  // |α| ≤ 0.1 rad: σ ≤ e^{−M(α0 − |α|)} ≈ 1e-8 (measured deviation ≤ 1e-8)
  for (double al = -0.1; al <= 0.1 + 1e-12; al += 0.005)
    EXPECT_NEAR(lift_coefficient(a, al), a.C_L_0 + a.C_L_alpha * al, 1e-8) << al;
  for (double al : {0.8, 1.0, 1.3, -0.9}) {
    const double s = std::sin(al);
    EXPECT_NEAR(lift_coefficient(a, al), 2.0 * (al > 0 ? 1 : -1) * s * s * std::cos(al), 1e-6);
  }
  EXPECT_NEAR(drag_coefficient(a, 0.1),
              a.C_D_p + std::pow(a.C_L_0 + a.C_L_alpha * 0.1, 2) / (kPi * a.e * a.AR), 1e-15);
}

TEST(FixedWingAero, WindAxesMapAirspeedOntoRelativeVelocity) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const Vector3 B_v(20.0 + 5.0 * U(rng), 3.0 * U(rng), 3.0 * U(rng));
    const Vector3 N_w(2.0 * U(rng), 2.0 * U(rng), 0.5 * U(rng));
    const Matrix3 C = Eigen::AngleAxisd(U(rng), Vector3(U(rng), U(rng), 1.0).normalized())
                          .toRotationMatrix();
    FixedWingWind wind;
    wind.N_w_s = N_w;
    wind.B_w_g = Vector3(U(rng), U(rng), U(rng));
    const AirData d = air_data(B_v, C, wind);
    EXPECT_LT((C_BW(d.alpha, d.beta) * Vector3(d.V_a, 0, 0) - d.B_v_r).norm(), 1e-12);
    EXPECT_LT((d.B_v_r - (B_v - C.transpose() * N_w - wind.B_w_g)).norm(), 1e-12);
    EXPECT_LT((C_BW(d.alpha, d.beta).transpose() * C_BW(d.alpha, d.beta) - Matrix3::Identity())
                  .norm(),
              1e-14);
  }
  EXPECT_THROW(air_data(Vector3::Zero(), Matrix3::Identity()), DomainError);
}

TEST(FixedWingPropulsion, SpeedBalancesMotorAndPropellerTorque) {
  const FixedWing a = fixed_wing_preset("aerosonde");
  for (double V : {0.0, 15.0, 25.0, 35.0}) {
    for (double dt : {0.3, 0.6, 1.0}) {
      const Propulsion p = propulsion(a, V, dt);
      ASSERT_GT(p.Omega, 0.0);
      const double Q_m = a.K_Q * ((a.V_max * dt - a.K_V * p.Omega) / a.R_motor - a.i0);
      EXPECT_NEAR(Q_m, p.Q_p, 1e-10 * std::max(1.0, std::abs(p.Q_p))) << V << " " << dt;
      const double n = p.Omega / (2 * kPi), J = V / (n * a.D_prop);
      const double C_T = a.C_T[0] + a.C_T[1] * J + a.C_T[2] * J * J;
      EXPECT_NEAR(p.T_p, a.rho * n * n * std::pow(a.D_prop, 4) * C_T, 1e-10 * std::abs(p.T_p));
      EXPECT_NEAR(p.J, J, 1e-14);
    }
  }
  // more throttle, more thrust; more airspeed at full throttle, less thrust
  EXPECT_LT(propulsion(a, 25, 0.5).T_p, propulsion(a, 25, 0.8).T_p);
  EXPECT_GT(propulsion(a, 20, 1.0).T_p, propulsion(a, 30, 1.0).T_p);
}

}  // namespace
}  // namespace rodyn
