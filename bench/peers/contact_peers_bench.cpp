// MuJoCo's mj_step on the ANYmal standing scene of bench/contact_bench.cpp's
// BM_RigidContactStepAnymalStanding, beside it: one full contact simulation step (kinematics,
// mass matrix, collision, the constraint solve, semi-implicit Euler), dt = 1 ms.
//   Scene: anymal.urdf with a free-flyer (tests/peers/mujoco_harness make_mujoco_with_contacts:
//   rodyn's exact inertias, no damping/armature/limits) on the plane z = 0, a sphere of radius
//   kFootRadius centred at each of LF_FOOT, LH_FOOT, RF_FOOT, RH_FOOT (only feet-floor pairs
//   collide), sliding friction μ = 0.8 (condim 3), MuJoCo's default solref/solimp, Newton solver,
//   no noslip. Posture q_j = {0, 0.4, −0.8, 0, −0.4, 0.8, ...} (rodyn's joint order), the feet
//   just touching, then settled for kSettleSteps under the joint PD; every iteration computes
//   τ_j = kp (q0_j − q_j) − kd u_j (kp = 80, kd = 2, zero on the base) from d->qpos/qvel into
//   qfrc_applied and calls mj_step; back to the settled state (qpos, qvel, warm start) every
//   50 steps, as the rodyn benchmark does.
//   BM_MjStepAnymalStanding/0: elliptic friction cones, /1: pyramidal
// Counters: ncon, nefc (constraint rows) and solver_iter (means over the timed steps); z_drift_1s
// (base height change) and creep_1s (largest horizontal displacement of a foot sphere's centre)
// over 1 s of standing from the settled state, checked before timing (an error unless the robot
// stands on 4 contacts with |z_drift_1s| ≤ 2 cm).
// Items/s = steps/s. BM_RodynStepAnymalStanding steps the same scene (spheres, PD, settling,
// resets; bench/support/anymal_standing_scene.hpp) with rodyn's rigid contacts and exact
// Coulomb friction (hard vs MuJoCo's soft contacts), with the same counters:
// ratio = BM_RodynStepAnymalStanding ns / BM_MjStepAnymalStanding/0 ns.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mujoco_harness.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"
#include "support/anymal_standing_scene.hpp"

namespace {

using namespace rodyn;
using peers::MjPeer;
using peers::make_mujoco_with_contacts;
using peers::set_state;

constexpr double kDt = bench::kStandDt;
constexpr double kKp = bench::kStandKp, kKd = bench::kStandKd;
constexpr double kMu = bench::kStandMu;
constexpr double kFootRadius = bench::kStandFootRadius;  // the URDF's foot collision sphere
constexpr int kSettleSteps = 1000;
constexpr int kCheckSteps = 1000;
constexpr int kResetEvery = 50;
// Standing: 4 contacts at every step and the base within 2 cm of the settled height after 1 s.
// Not tighter: MuJoCo's soft friction lets loaded feet creep (about 1 cm/s here, legs splaying).
constexpr double kMaxDrift = 0.02;
const double* const kPosture = bench::kStandPosture;

struct StandingScene {
  Model model;
  MjPeer p;
  std::vector<int> foot_geom;            ///< MuJoCo geom ids of the feet
  std::vector<int> pd_qpos, pd_dof;      ///< MuJoCo qpos / dof index of each actuated joint
  std::vector<double> pd_ref;            ///< q0_j
  std::vector<mjtNum> qpos, qvel, warm;  ///< the settled state
  double touch_z = 0.0;                  ///< base height with the feet just touching

  explicit StandingScene(mjtCone cone)
      : model(load_urdf(std::string(RODYN_SHARED_MODELS_DIR) + "/anymal.urdf",
                        RootJoint::FreeFlyer)) {
    const std::vector<std::string> feet = {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"};
    p = make_mujoco_with_contacts(model, std::string(RODYN_SHARED_MODELS_DIR) + "/anymal.urdf",
                                  feet, kFootRadius, kMu);
    p.m->opt.timestep = kDt;
    p.m->opt.cone = cone;
    for (const std::string& f : feet) foot_geom.push_back(mj_name2id(p.m, mjOBJ_GEOM, f.c_str()));

    Eigen::VectorXd q0 = neutral(model);
    for (int k = 0; k < 12; ++k) q0[7 + k] = kPosture[k];
    for (int k = 0; k < model.nv - 6; ++k) {
      pd_qpos.push_back(p.qpos_of_q[static_cast<std::size_t>(7 + k)]);
      pd_dof.push_back(p.dof_of_v[static_cast<std::size_t>(6 + k)]);
      pd_ref.push_back(q0[7 + k]);
    }
    set_state(model, p, q0, Eigen::VectorXd::Zero(model.nv));
    mj_kinematics(p.m, p.d);
    double lowest = 1e9;
    for (int g : foot_geom) lowest = std::min(lowest, p.d->geom_xpos[3 * g + 2] - kFootRadius);
    q0[2] -= lowest;  // feet on the ground
    touch_z = q0[2];
    set_state(model, p, q0, Eigen::VectorXd::Zero(model.nv));
    mju_zero(p.d->qfrc_applied, p.m->nv);
    for (int k = 0; k < kSettleSteps; ++k) step();
    qpos.assign(p.d->qpos, p.d->qpos + p.m->nq);
    qvel.assign(p.d->qvel, p.d->qvel + p.m->nv);
    warm.assign(p.d->qacc_warmstart, p.d->qacc_warmstart + p.m->nv);
  }

  void step() {
    mjData* d = p.d;
    for (std::size_t k = 0; k < pd_dof.size(); ++k)
      d->qfrc_applied[pd_dof[k]] = kKp * (pd_ref[k] - d->qpos[pd_qpos[k]]) -
                                   kKd * d->qvel[pd_dof[k]];
    mj_step(p.m, d);
  }

  void reset() {
    std::copy(qpos.begin(), qpos.end(), p.d->qpos);
    std::copy(qvel.begin(), qvel.end(), p.d->qvel);
    std::copy(warm.begin(), warm.end(), p.d->qacc_warmstart);
  }
};

struct StandReport {
  double z_drift = 0.0;  ///< base height after − before, m
  double z_range = 0.0;  ///< max − min base height over the run, m
  double creep = 0.0;    ///< largest horizontal displacement of a foot centre, m
  int ncon_min = 1 << 30, ncon_max = 0;
  double iter_mean = 0.0;
};

// Stands `steps` steps from the settled state (which it restores after) and measures.
StandReport stand(StandingScene& s, int steps) {
  s.reset();
  mj_kinematics(s.p.m, s.p.d);
  std::vector<double> xy0;
  for (int g : s.foot_geom)
    for (int k = 0; k < 2; ++k) xy0.push_back(s.p.d->geom_xpos[3 * g + k]);
  const double z0 = s.p.d->qpos[s.p.qpos_of_q[2]];
  double zmin = z0, zmax = z0;
  StandReport r;
  for (int n = 0; n < steps; ++n) {
    s.step();
    const double z = s.p.d->qpos[s.p.qpos_of_q[2]];
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
    r.ncon_min = std::min(r.ncon_min, s.p.d->ncon);
    r.ncon_max = std::max(r.ncon_max, s.p.d->ncon);
    r.iter_mean += s.p.d->solver_iter;
  }
  mj_kinematics(s.p.m, s.p.d);  // geom_xpos of the final qpos
  for (std::size_t f = 0; f < s.foot_geom.size(); ++f) {
    const int g = s.foot_geom[f];
    r.creep = std::max(r.creep, std::hypot(s.p.d->geom_xpos[3 * g] - xy0[2 * f],
                                           s.p.d->geom_xpos[3 * g + 1] - xy0[2 * f + 1]));
  }
  r.z_drift = s.p.d->qpos[s.p.qpos_of_q[2]] - z0;
  r.z_range = zmax - zmin;
  r.iter_mean /= steps;
  s.reset();
  return r;
}

void BM_MjStepAnymalStanding(benchmark::State& state) {
  StandingScene s(state.range(0) == 0 ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL);
  const StandReport r = stand(s, kCheckSteps);
  if (r.ncon_min != 4 || r.ncon_max != 4 || std::abs(r.z_drift) > kMaxDrift) {
    state.SkipWithError("MuJoCo's ANYmal does not stand on its 4 feet");
    return;
  }
  long n = 0, ncon = 0, nefc = 0, iter = 0;
  for (auto _ : state) {
    s.step();
    ncon += s.p.d->ncon;
    nefc += s.p.d->nefc;
    iter += s.p.d->solver_iter;
    if (++n % kResetEvery == 0) {
      state.PauseTiming();
      s.reset();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(n);
  state.SetLabel(state.range(0) == 0 ? "elliptic" : "pyramidal");
  state.counters["ncon"] = static_cast<double>(ncon) / static_cast<double>(n);
  state.counters["nefc"] = static_cast<double>(nefc) / static_cast<double>(n);
  state.counters["solver_iter"] = static_cast<double>(iter) / static_cast<double>(n);
  state.counters["z_drift_1s"] = r.z_drift;
  state.counters["creep_1s"] = r.creep;
}
BENCHMARK(BM_MjStepAnymalStanding)->Arg(0)->Arg(1);

// rodyn's RigidContactStepper on the same scene (bench/support/anymal_standing_scene.hpp),
// with the same counters: z_drift_1s, creep_1s (largest horizontal displacement of a foot
// frame over 1 s from the settled state).
void BM_RodynStepAnymalStanding(benchmark::State& state) {
  bench::AnymalStanding s(RODYN_SHARED_MODELS_DIR);
  const char* feet[] = {"LF_FOOT", "LH_FOOT", "RF_FOOT", "RH_FOOT"};
  Data d(s.model);
  auto feet_xy = [&](std::vector<double>& xy) {
    forward_kinematics(s.model, d, s.q);
    xy.clear();
    for (const char* f : feet) {
      const Vector3 p = frame_placement(s.model, d, s.model.frame_id(f)).r;
      xy.push_back(p.x());
      xy.push_back(p.y());
    }
  };
  s.reset();
  std::vector<double> xy0, xy1;
  feet_xy(xy0);
  const double z0 = s.q[2];
  int active_min = 4;
  for (int k = 0; k < kCheckSteps; ++k) {
    s.step();
    active_min = std::min(active_min, s.stepper.report().active);
  }
  feet_xy(xy1);
  double creep = 0.0;
  for (std::size_t f = 0; f < 4; ++f)
    creep = std::max(creep, std::hypot(xy1[2 * f] - xy0[2 * f], xy1[2 * f + 1] - xy0[2 * f + 1]));
  const double z_drift = s.q[2] - z0;
  if (active_min != 4 || std::abs(z_drift) > kMaxDrift) {
    state.SkipWithError("rodyn's ANYmal does not stand on its 4 feet");
    return;
  }
  s.reset();
  long n = 0, iterations = 0;
  for (auto _ : state) {
    s.step();
    iterations += s.stepper.report().accuracy.iterations;
    if (++n % kResetEvery == 0) {
      state.PauseTiming();
      s.reset();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(n);
  state.SetLabel("rigid, exact Coulomb");
  state.counters["ncon"] = s.stepper.report().active;
  state.counters["solver_iter"] = static_cast<double>(iterations) / static_cast<double>(n);
  state.counters["z_drift_1s"] = z_drift;
  state.counters["creep_1s"] = creep;
}
BENCHMARK(BM_RodynStepAnymalStanding);

}  // namespace
