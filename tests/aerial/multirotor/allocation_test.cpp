#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/no_alloc.hpp"
#include "rodyn/aerial/multirotor/allocation.hpp"
#include "rodyn/core/error.hpp"
#include "support/record.hpp"
#include "support/test_models.hpp"

namespace rodyn {
namespace {

Multirotor layout(RotorLayout l) {
  return make_multirotor(l, 0.2, 1.2, Vector3(0.01, 0.012, 0.02).asDiagonal(), 6e-6, 1.2e-7,
                         1200.0, 50.0);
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

TEST(Allocation, WrenchMatrixTimesPseudoInverseIsIdentityForAllLayouts) {
  for (RotorLayout l : {RotorLayout::QuadX, RotorLayout::QuadPlus, RotorLayout::Hexa,
                        RotorLayout::Octo}) {
    const Multirotor v = layout(l);
    const WrenchMatrix A = wrench_matrix(v);
    const AllocationMatrix P = allocation_matrix(v);
    EXPECT_LT((A * P - Matrix4::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Allocation, AllocateThenWrenchRoundTripsFeasibleWrenchesQuadAndHexa) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (RotorLayout l : {RotorLayout::QuadX, RotorLayout::Hexa}) {
    const Multirotor v = layout(l);
    for (int k = 0; k < 50; ++k) {
      const Vector4 w(v.mass * 9.81 * (1.0 + 0.2 * U(rng)), 0.1 * U(rng), 0.1 * U(rng),
                      0.01 * U(rng));
      const Allocation a = allocate(v, w);
      ASSERT_FALSE(a.saturated);
      EXPECT_LT((a.wrench - w).cwiseAbs().maxCoeff(), 1e-10 * w[0]);
      EXPECT_LT((rotor_wrench(v, a.omega) - w).cwiseAbs().maxCoeff(), 1e-10 * w[0]);
    }
  }
}

TEST(Allocation, MomentSignsFollowBodyAxes) {
  // Rotor on +y produces +roll (M_x > 0); rotor on +x produces −pitch; s = +1 gives +yaw.
  const Multirotor v = layout(RotorLayout::QuadPlus);  // rotor 0 on +x, 1 on +y
  const WrenchMatrix A = wrench_matrix(v);
  EXPECT_NEAR(A(2, 0), -v.k_thrust * 0.2, 1e-15);
  EXPECT_NEAR(A(1, 1), v.k_thrust * 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(A(3, 0), v.k_drag);
  EXPECT_DOUBLE_EQ(A(3, 1), -v.k_drag);
}

TEST(Allocation, SaturationReducesYawFirstThenScalesRollPitchKeepingThrust) {
  const Multirotor v = layout(RotorLayout::QuadX);
  const double T = v.mass * 9.81;
  // Large yaw request: thrust and roll kept, yaw reduced.
  const Allocation a = allocate(v, Vector4(T, 0.05, 0.0, 5.0));
  EXPECT_TRUE(a.saturated);
  EXPECT_LT(a.yaw_scale, 1.0);
  EXPECT_DOUBLE_EQ(a.roll_pitch_scale, 1.0);
  EXPECT_NEAR(a.wrench[0], T, 1e-9 * T);
  EXPECT_NEAR(a.wrench[1], 0.05, 1e-9);
  // Huge roll/pitch: yaw dropped, thrust kept, direction of (M_x, M_y) kept.
  const Allocation b = allocate(v, Vector4(T, 50.0, -25.0, 0.1));
  EXPECT_EQ(b.yaw_scale, 0.0);
  EXPECT_LT(b.roll_pitch_scale, 1.0);
  EXPECT_NEAR(b.wrench[0], T, 1e-9 * T);
  EXPECT_NEAR(b.wrench[1] / b.wrench[2], -2.0, 1e-9);
  // Rotor limits respected.
  for (const Allocation* r : {&a, &b})
    for (int i = 0; i < v.n; ++i) {
      EXPECT_GE(r->omega[i], v.omega_min - 1e-9);
      EXPECT_LE(r->omega[i], v.omega_max + 1e-9);
    }
  // Infeasible thrust is clamped.
  const Allocation c = allocate(v, Vector4(1e6, 0, 0, 0));
  EXPECT_TRUE(c.thrust_clamped);
  EXPECT_NEAR(c.wrench[0], v.n * v.k_thrust * v.omega_max * v.omega_max, 1e-6);
}

// Firefly (hexa, alternating spins) without rotor 0: the pseudo-inverse of the remaining five
// asks rotor 3 (opposite) for a negative ω²; the cascaded inverse fixes it at its bound and
// redistributes, so hover is exact, and tilt requests stay exact in (T, M_x, M_y) with yaw freed.
TEST(Allocation, LostHexaRotorIsRedistributedKeepingThrustAndTiltExact) {
  Multirotor v = multirotor_preset("firefly");
  v.efficiency[0] = 0.0;
  const double T = v.mass * 9.81;
  const Allocation h = allocate(v, Vector4(T, 0, 0, 0));
  EXPECT_FALSE(h.saturated);
  EXPECT_EQ(h.omega[0], 0.0);
  EXPECT_LT(h.omega[3], 1e-3 * h.omega[1]);
  EXPECT_LT((h.wrench - Vector4(T, 0, 0, 0)).norm(), 1e-9 * T);
  for (const Vector3& m : {Vector3(0.05, 0.0, 0.0), Vector3(0.0, -0.08, 0.0), Vector3(-0.03, 0.04, 0.0)}) {
    const Allocation a = allocate(v, Vector4(T, m.x(), m.y(), 0.0));
    EXPECT_NEAR(a.wrench[0], T, 1e-9 * T);
    EXPECT_NEAR(a.wrench[1], m.x(), 1e-9);
    EXPECT_NEAR(a.wrench[2], m.y(), 1e-9);
    EXPECT_EQ(a.roll_pitch_scale, 1.0);
    for (int i = 0; i < v.n; ++i) EXPECT_LE(a.omega[i], v.omega_max * (1 + 1e-12));
  }
  // Healthy efficiencies scale the wrench matrix: η = 0.5 halves that rotor's column.
  Multirotor w = multirotor_preset("firefly");
  const WrenchMatrix A1 = wrench_matrix(w);
  w.efficiency[2] = 0.5;
  EXPECT_LT((wrench_matrix(w).col(2) - 0.5 * A1.col(2)).norm(), 1e-20);
  w.efficiency[2] = 1.5;
  EXPECT_THROW(check_multirotor(w), DomainError);
}

TEST(Allocation, AllocateDoesNotAllocate) {
  const Multirotor v = layout(RotorLayout::Octo);
  Allocation a;
  {
    test::NoAllocGuard guard;
    a = allocate(v, Vector4(v.mass * 9.81, 0.3, -0.2, 0.05));
  }
  EXPECT_EQ(a.omega.size(), 8);
}

TEST(Multirotor, FromUrdfGivesTotalMassAndCompositeInertia) {
  const Multirotor base = multirotor_preset("hummingbird");
  const Multirotor v =
      multirotor_from_urdf(test::shared_model_path("iris_simple"), base);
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

}  // namespace
}  // namespace rodyn

#include <fstream>
#include <map>
#include <sstream>

namespace rodyn {
namespace {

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
