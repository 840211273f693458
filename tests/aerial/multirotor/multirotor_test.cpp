#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "rodyn/aerial/multirotor/allocation.hpp"
#include "rodyn/aerial/multirotor/multirotor.hpp"
#include "rodyn/core/error.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

Multirotor layout(RotorLayout l) {
  return make_multirotor(l, 0.2, 1.2, Vector3(0.01, 0.012, 0.02).asDiagonal(), 6e-6, 1.2e-7, 1200.0,
                         50.0);
}

TEST(Multirotor, PresetsMatchPublishedValues) {
  const Multirotor cf = multirotor_preset("crazyflie");
  EXPECT_EQ(cf.n, 4);
  EXPECT_DOUBLE_EQ(cf.mass, 0.03);
  EXPECT_DOUBLE_EQ(cf.k_thrust, 2.3e-8);
  EXPECT_DOUBLE_EQ(cf.k_drag, 7.8e-10);
  EXPECT_DOUBLE_EQ(cf.omega_max, 2500.0);
  EXPECT_NEAR(cf.rotor_position[0].norm(), 0.046, 1e-15);
  const Multirotor hb = multirotor_preset("hummingbird");
  EXPECT_DOUBLE_EQ(hb.k_thrust, 5.57e-6);
  EXPECT_DOUBLE_EQ(hb.inertia(2, 2), 0.0072);
  const Multirotor ff = multirotor_preset("firefly");
  EXPECT_EQ(ff.n, 6);
  EXPECT_DOUBLE_EQ(ff.mass, 1.53);
  EXPECT_NEAR(ff.k_drag, 0.016 * 8.54858e-6, 1e-20);
  EXPECT_THROW(multirotor_preset("nope"), NameError);
}

TEST(Multirotor, HoverSpeedIsClosedFormAndThrustEqualsWeight) {
  for (const char* name : {"crazyflie", "hummingbird", "firefly"}) {
    const Multirotor v = multirotor_preset(name);
    const double w_h = hover_rotor_speed(v);
    EXPECT_NEAR(w_h, std::sqrt(v.mass * 9.81 / (v.n * v.k_thrust)), 1e-12 * w_h) << name;
    const Allocation a = allocate(v, Vector4(v.mass * 9.81, 0, 0, 0));
    EXPECT_FALSE(a.saturated) << name;
    for (int i = 0; i < v.n; ++i) EXPECT_NEAR(a.omega[i], w_h, 1e-9 * w_h) << name;
    EXPECT_NEAR(a.wrench[0], v.mass * 9.81, 1e-12 * v.mass * 9.81) << name;
    EXPECT_NEAR(a.wrench.tail<3>().norm(), 0.0, 1e-12 * v.mass) << name;
  }
}

TEST(Multirotor, FromUrdfGivesTotalMassAndCompositeInertia) {
  const Multirotor base = multirotor_preset("hummingbird");
  const Multirotor v = multirotor_from_urdf(test::shared_model_path("iris_simple"), base);
  // iris_simple: base 1.5 kg + imu 0.015 kg + 4 rotors × 0.005 kg.
  EXPECT_NEAR(v.mass, 1.535, 1e-12);
  test::record("inertia_xx_kg_m2", v.inertia(0, 0));
  test::record("inertia_yy_kg_m2", v.inertia(1, 1));
  test::record("inertia_zz_kg_m2", v.inertia(2, 2));
  EXPECT_GT(v.inertia(0, 0), 0.029125);  // rotors add about the x axis
  EXPECT_GT(v.inertia(2, 2), 0.055225);
  EXPECT_NEAR(v.inertia(0, 1), v.inertia(1, 0), 1e-15);
  EXPECT_EQ(v.n, 4);
}

TEST(Multirotor, InvalidDescriptionsThrow) {
  EXPECT_THROW(make_multirotor(RotorLayout::QuadX, -1.0, 1.0, Matrix3::Identity(), 1e-6, 1e-8,
                               100.0),
               DomainError);
  EXPECT_THROW(make_multirotor(RotorLayout::QuadX, 0.2, 1.0, -Matrix3::Identity(), 1e-6, 1e-8,
                               100.0),
               DomainError);
  const Multirotor v = layout(RotorLayout::QuadX);
  EXPECT_THROW(rotor_wrench(v, RotorVector::Zero(3)), SizeError);
}

// Minimal reader for data/vehicles/multirotors.yaml: "vehicle:" blocks of "key: value" lines.
std::map<std::string, std::map<std::string, std::string>> read_vehicle_yaml() {
  std::ifstream in(std::string(RODYN_SOURCE_DIR) + "/data/vehicles/multirotors.yaml");
  std::map<std::string, std::map<std::string, std::string>> out;
  std::string line, cur;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon), val = line.substr(colon + 1);
    const bool top = !key.empty() && key[0] != ' ';
    key.erase(0, key.find_first_not_of(' '));
    val.erase(0, val.find_first_not_of(' '));
    val.erase(val.find_last_not_of(' ') + 1);
    if (top) cur = key;
    else out[cur][key] = val;
  }
  return out;
}

TEST(Multirotor, DataFileAgreesWithCompiledPresets) {
  const auto y = read_vehicle_yaml();
  ASSERT_EQ(y.size(), 3u);
  for (const auto& kv : y) {
    const Multirotor v = multirotor_preset(kv.first);
    const auto& f = kv.second;
    double m = std::stod(f.at("mass"));
    if (kv.first == "firefly") m += 6 * 0.005;  // rotor masses (see the yaml comment)
    EXPECT_DOUBLE_EQ(v.mass, m) << kv.first;
    EXPECT_EQ(v.n, std::stoi(f.at("rotors"))) << kv.first;
    EXPECT_DOUBLE_EQ(v.k_thrust, std::stod(f.at("k_thrust"))) << kv.first;
    const double kd = f.count("k_drag") ? std::stod(f.at("k_drag"))
                                        : std::stod(f.at("moment_constant")) * v.k_thrust;
    EXPECT_DOUBLE_EQ(v.k_drag, kd) << kv.first;
    EXPECT_DOUBLE_EQ(v.omega_max, std::stod(f.at("omega_max"))) << kv.first;
    EXPECT_NEAR(v.rotor_position[0].norm(), std::stod(f.at("arm_length")), 1e-15) << kv.first;
    std::string in = f.at("inertia");
    for (char& c : in)
      if (c == '[' || c == ']' || c == ',') c = ' ';
    std::istringstream ss(in);
    for (int i = 0; i < 3; ++i) {
      double d = 0;
      ss >> d;
      EXPECT_DOUBLE_EQ(v.inertia(i, i), d) << kv.first;
    }
  }
}

}  // namespace
}  // namespace rodyn
