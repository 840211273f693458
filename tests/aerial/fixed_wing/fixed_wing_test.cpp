#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "rodyn/io/fixed_wing_file.hpp"
#include "rodyn/aerial/fixed_wing/fixed_wing.hpp"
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
  const double a[] = {p.mass,        p.Jx,     p.Jy,       p.Jz,      p.Jxz,       p.S,
                      p.b,           p.c,      p.e,        p.AR,      p.C_L_alpha, p.C_m_q,
                      p.C_n_delta_r, p.K_V,    p.K_Q,      p.V_max,   p.R_motor,   p.i0,
                      p.M,           p.alpha0, p.Gamma.G1, p.Gamma.G8};
  const double b[] = {y.mass,        y.Jx,     y.Jy,       y.Jz,      y.Jxz,       y.S,
                      y.b,           y.c,      y.e,        y.AR,      y.C_L_alpha, y.C_m_q,
                      y.C_n_delta_r, y.K_V,    y.K_Q,      y.V_max,   y.R_motor,   y.i0,
                      y.M,           y.alpha0, y.Gamma.G1, y.Gamma.G8};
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
  const std::string msg =
      error_of([&] { fixed_wing_from_yaml(parse_yaml(text, "aerosonde.yaml")); });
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

}  // namespace
}  // namespace rodyn
