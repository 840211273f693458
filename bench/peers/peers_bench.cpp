// rodyn vs Orocos KDL 1.5.1 vs MuJoCo 2.2.2 in one binary, on the same URDFs and states.
// Benchmarks are named MODEL/OP/LIB; after the run a table of medians (or means without
// --benchmark_repetitions) and rodyn/peer ratios is printed (ratio < 1: rodyn is faster).
//
// OP (what each library computes per call; every call starts from q, u, ... alone):
//   fk      placements of all bodies: rodyn forward_kinematics(q) | mj_kinematics
//   fk_tip  pose of the tip frame:    rodyn FK + frame_placement  | KDL ChainFkSolverPos_recursive
//   jac_tip tip Jacobian (world axes at the tip): rodyn compute_joint_jacobians + frame_jacobian |
//           KDL ChainJntToJacSolver | mj_kinematics + mj_comPos + mj_jac
//   id      τ = M u̇ + b + g: rodyn rnea | KDL ChainIdSolver_RNE / TreeIdSolver_RNE |
//           mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 1)
//   nle     b + g: rodyn nonlinear_effects | KDL JntToCoriolis + JntToGravity |
//           mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 0)
//   M       mass matrix: rodyn crba | KDL ChainDynParam::JntToMass |
//           mj_kinematics + mj_comPos + mj_crb + mj_fullM
//   fd      u̇ = M⁻¹(τ − b − g): rodyn aba | mj_forward (constraints disabled)
// Models: panda (9 dof incl. fingers; KDL tree ID only), panda_arm (panda without the finger
// links, 7 dof: the KDL chain panda_link0 → panda_hand_tcp holds every link), ur5_robot (KDL
// chain world → tool0), solo12/anymal/talos_reduced with a free-flyer (no KDL: no floating base).

#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "kdl_harness.hpp"
#include "mujoco_harness.hpp"
#include "peer_urdf.hpp"
#include "rodyn/dynamics/aba.hpp"
#include "rodyn/dynamics/crba.hpp"
#include "rodyn/dynamics/nonlinear_effects.hpp"
#include "rodyn/dynamics/rnea.hpp"
#include "rodyn/kinematics/forward_kinematics.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/model/configuration.hpp"
#include "rodyn/model/urdf.hpp"

namespace rodyn {
namespace {

constexpr int kPool = 64;

std::string model_path(const std::string& stem) {
  return std::string(RODYN_SHARED_MODELS_DIR) + "/" + stem + ".urdf";
}

struct Bench {
  std::string name;
  Model model;
  Data data;
  int tip = 0;  // rodyn frame of the tip
  std::vector<Eigen::VectorXd> q, u, du, tau;
  Matrix6X J;
  std::unique_ptr<peers::KdlModel> kdl;  // chain/tree, when KDL applies
  bool kdl_chain = false;
  std::unique_ptr<peers::MjPeer> mj;
  int mj_tip_body = 0;

  Bench(std::string n, Model m, const std::string& tip_frame)
      : name(std::move(n)), model(std::move(m)), data(model), J(6, model.nv) {
    tip = model.frame_id(tip_frame);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> unif(-1.0, 1.0);
    for (int s = 0; s < kPool; ++s) {
      q.push_back(random_configuration(model, rng));
      Eigen::VectorXd a(model.nv), b(model.nv), c(model.nv);
      for (int k = 0; k < model.nv; ++k) {
        a[k] = unif(rng);
        b[k] = unif(rng);
        c[k] = 10.0 * unif(rng);
      }
      u.push_back(a);
      du.push_back(b);
      tau.push_back(c);
    }
  }
};

std::vector<std::unique_ptr<Bench>>& benches() {
  static std::vector<std::unique_ptr<Bench>> list;
  return list;
}

void setup() {
  auto& L = benches();
  {
    auto b = std::make_unique<Bench>("panda", load_urdf(model_path("panda")), "panda_hand_tcp");
    b->kdl = std::make_unique<peers::KdlModel>(peers::make_kdl(
        b->model, peers::read_text(model_path("panda")), "panda_link0", "panda_hand_tcp"));
    b->mj = std::make_unique<peers::MjPeer>(peers::make_mujoco(b->model, model_path("panda")));
    L.push_back(std::move(b));
  }
  {
    const std::string xml = peers::remove_links(peers::read_text(model_path("panda")),
                                                {"panda_leftfinger", "panda_rightfinger"});
    auto b = std::make_unique<Bench>("panda_arm",
                                     load_urdf_string(xml, RootJoint::Fixed, "panda_arm"),
                                     "panda_hand_tcp");
    b->kdl = std::make_unique<peers::KdlModel>(peers::make_kdl(b->model, xml, "panda_link0",
                                                               "panda_hand_tcp"));
    b->kdl_chain = true;
    L.push_back(std::move(b));
  }
  {
    auto b = std::make_unique<Bench>("ur5_robot", load_urdf(model_path("ur5_robot")), "tool0");
    b->kdl = std::make_unique<peers::KdlModel>(
        peers::make_kdl(b->model, peers::read_text(model_path("ur5_robot")), "world", "tool0"));
    b->kdl_chain = true;
    b->mj = std::make_unique<peers::MjPeer>(peers::make_mujoco(b->model, model_path("ur5_robot")));
    L.push_back(std::move(b));
  }
  for (const char* stem : {"solo12", "anymal", "talos_reduced"}) {
    Model m = load_urdf(model_path(stem), RootJoint::FreeFlyer);
    const std::string tip = m.body_name[m.nbodies - 1];
    auto b = std::make_unique<Bench>(stem, std::move(m), tip);
    b->mj = std::make_unique<peers::MjPeer>(peers::make_mujoco(b->model, model_path(stem)));
    L.push_back(std::move(b));
  }
  for (auto& b : L)
    if (b->mj) b->mj_tip_body = b->mj->body_of[b->model.frames[b->tip].body];
}

// ---- rodyn ---------------------------------------------------------------------------------

#define RODYN_LOOP(body)        \
  int s = 0;                    \
  for (auto _ : st) {           \
    body;                       \
    benchmark::ClobberMemory(); \
    s = (s + 1) % kPool;        \
  }

void rodyn_fk(benchmark::State& st, Bench* b) {
  RODYN_LOOP(benchmark::DoNotOptimize(forward_kinematics(b->model, b->data, b->q[s]).data()))
}
void rodyn_fk_tip(benchmark::State& st, Bench* b) {
  RODYN_LOOP(forward_kinematics(b->model, b->data, b->q[s]);
             Transform T = frame_placement(b->model, b->data, b->tip); benchmark::DoNotOptimize(T))
}
void rodyn_jac_tip(benchmark::State& st, Bench* b) {
  RODYN_LOOP(compute_joint_jacobians(b->model, b->data, b->q[s]);
             frame_jacobian(b->model, b->data, b->tip, ReferenceFrame::World, b->J);
             benchmark::DoNotOptimize(b->J.data()))
}
void rodyn_id(benchmark::State& st, Bench* b) {
  RODYN_LOOP(benchmark::DoNotOptimize(rnea(b->model, b->data, b->q[s], b->u[s], b->du[s]).data()))
}
void rodyn_nle(benchmark::State& st, Bench* b) {
  RODYN_LOOP(
      benchmark::DoNotOptimize(nonlinear_effects(b->model, b->data, b->q[s], b->u[s]).data()))
}
void rodyn_M(benchmark::State& st, Bench* b) {
  RODYN_LOOP(benchmark::DoNotOptimize(crba(b->model, b->data, b->q[s]).data()))
}
void rodyn_fd(benchmark::State& st, Bench* b) {
  RODYN_LOOP(benchmark::DoNotOptimize(aba(b->model, b->data, b->q[s], b->u[s], b->tau[s]).data()))
}

// ---- KDL (inputs converted to JntArrays outside the timed loop) -----------------------------

struct KdlInputs {
  std::vector<KDL::JntArray> q, u, du;
  KdlInputs(const Bench& b, const std::vector<int>& map) {
    for (int s = 0; s < kPool; ++s) {
      q.emplace_back();
      u.emplace_back();
      du.emplace_back();
      peers::to_kdl(b.q[s], map, q.back());
      peers::to_kdl(b.u[s], map, u.back());
      peers::to_kdl(b.du[s], map, du.back());
    }
  }
};

void kdl_fk_tip(benchmark::State& st, Bench* b) {
  const KdlInputs in(*b, b->kdl->chain_v);
  KDL::ChainFkSolverPos_recursive fk(b->kdl->chain);
  KDL::Frame F;
  RODYN_LOOP(fk.JntToCart(in.q[s], F); benchmark::DoNotOptimize(F))
}
void kdl_jac_tip(benchmark::State& st, Bench* b) {
  const KdlInputs in(*b, b->kdl->chain_v);
  KDL::ChainJntToJacSolver jac(b->kdl->chain);
  KDL::Jacobian J(b->kdl->chain.getNrOfJoints());
  RODYN_LOOP(jac.JntToJac(in.q[s], J); benchmark::DoNotOptimize(J.data.data()))
}
void kdl_chain_id(benchmark::State& st, Bench* b) {
  const KdlInputs in(*b, b->kdl->chain_v);
  KDL::ChainIdSolver_RNE id(b->kdl->chain, b->kdl->gravity);
  KDL::Wrenches f(b->kdl->chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau(b->kdl->chain.getNrOfJoints());
  RODYN_LOOP(id.CartToJnt(in.q[s], in.u[s], in.du[s], f, tau);
             benchmark::DoNotOptimize(tau.data.data()))
}
void kdl_tree_id(benchmark::State& st, Bench* b) {
  const KdlInputs in(*b, b->kdl->tree_v);
  KDL::TreeIdSolver_RNE id(b->kdl->tree, b->kdl->gravity);
  const KDL::WrenchMap f;
  KDL::JntArray tau(b->kdl->tree.getNrOfJoints());
  RODYN_LOOP(id.CartToJnt(in.q[s], in.u[s], in.du[s], f, tau);
             benchmark::DoNotOptimize(tau.data.data()))
}
void kdl_nle(benchmark::State& st, Bench* b) {
  const KdlInputs in(*b, b->kdl->chain_v);
  KDL::ChainDynParam dyn(b->kdl->chain, b->kdl->gravity);
  const unsigned n = b->kdl->chain.getNrOfJoints();
  KDL::JntArray c(n), g(n);
  RODYN_LOOP(dyn.JntToCoriolis(in.q[s], in.u[s], c); dyn.JntToGravity(in.q[s], g);
             benchmark::DoNotOptimize(c.data.data()); benchmark::DoNotOptimize(g.data.data()))
}
void kdl_M(benchmark::State& st, Bench* b) {
  const KdlInputs in(*b, b->kdl->chain_v);
  KDL::ChainDynParam dyn(b->kdl->chain, b->kdl->gravity);
  KDL::JntSpaceInertiaMatrix H(b->kdl->chain.getNrOfJoints());
  RODYN_LOOP(dyn.JntToMass(in.q[s], H); benchmark::DoNotOptimize(H.data.data()))
}

// ---- MuJoCo (state written into mjData inside the loop: a plain copy, as for every call) ----

struct MjInputs {
  std::vector<std::vector<mjtNum>> qpos, qvel, qacc, qfrc;
  MjInputs(const Bench& b) {
    const peers::MjPeer& p = *b.mj;
    for (int s = 0; s < kPool; ++s) {
      std::vector<mjtNum> a(p.m->nq), v(p.m->nv), dv(p.m->nv), f(p.m->nv);
      for (int k = 0; k < b.model.nq; ++k) a[p.qpos_of_q[k]] = b.q[s][k];
      peers::to_dofs(p, b.u[s], v.data());
      peers::to_dofs(p, b.du[s], dv.data());
      peers::to_dofs(p, b.tau[s], f.data());
      qpos.push_back(a);
      qvel.push_back(v);
      qacc.push_back(dv);
      qfrc.push_back(f);
    }
  }
  void load(mjData* d, int s, bool vel, bool acc, bool frc) const {
    mju_copy(d->qpos, qpos[s].data(), static_cast<int>(qpos[s].size()));
    if (vel) mju_copy(d->qvel, qvel[s].data(), static_cast<int>(qvel[s].size()));
    if (acc) mju_copy(d->qacc, qacc[s].data(), static_cast<int>(qacc[s].size()));
    if (frc) mju_copy(d->qfrc_applied, qfrc[s].data(), static_cast<int>(qfrc[s].size()));
  }
};

void mj_fk(benchmark::State& st, Bench* b) {
  const MjInputs in(*b);
  mjModel* m = b->mj->m;
  mjData* d = b->mj->d;
  RODYN_LOOP(in.load(d, s, false, false, false); mj_kinematics(m, d);
             benchmark::DoNotOptimize(d->xpos))
}
void mj_jac_tip(benchmark::State& st, Bench* b) {
  const MjInputs in(*b);
  mjModel* m = b->mj->m;
  mjData* d = b->mj->d;
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  const int body = b->mj_tip_body;
  const Transform T_BF = b->model.frames[b->tip].T_BF;
  RODYN_LOOP(in.load(d, s, false, false, false); mj_kinematics(m, d); mj_comPos(m, d);
             mjtNum point[3]; for (int r = 0; r < 3; ++r) point[r] =
                                  d->xpos[3 * body + r] + d->xmat[9 * body + 3 * r] * T_BF.r[0] +
                                  d->xmat[9 * body + 3 * r + 1] * T_BF.r[1] +
                                  d->xmat[9 * body + 3 * r + 2] * T_BF.r[2];
             mj_jac(m, d, jacp.data(), jacr.data(), point, body);
             benchmark::DoNotOptimize(jacp.data()); benchmark::DoNotOptimize(jacr.data()))
}
void mj_id(benchmark::State& st, Bench* b) {
  const MjInputs in(*b);
  mjModel* m = b->mj->m;
  mjData* d = b->mj->d;
  std::vector<mjtNum> res(m->nv);
  RODYN_LOOP(in.load(d, s, true, true, false); mj_kinematics(m, d); mj_comPos(m, d);
             mj_comVel(m, d); mj_rne(m, d, 1, res.data()); benchmark::DoNotOptimize(res.data()))
}
void mj_nle(benchmark::State& st, Bench* b) {
  const MjInputs in(*b);
  mjModel* m = b->mj->m;
  mjData* d = b->mj->d;
  std::vector<mjtNum> res(m->nv);
  RODYN_LOOP(in.load(d, s, true, false, false); mj_kinematics(m, d); mj_comPos(m, d);
             mj_comVel(m, d); mj_rne(m, d, 0, res.data()); benchmark::DoNotOptimize(res.data()))
}
void mj_M(benchmark::State& st, Bench* b) {
  const MjInputs in(*b);
  mjModel* m = b->mj->m;
  mjData* d = b->mj->d;
  std::vector<mjtNum> M(static_cast<std::size_t>(m->nv) * m->nv);
  RODYN_LOOP(in.load(d, s, false, false, false); mj_kinematics(m, d); mj_comPos(m, d); mj_crb(m, d);
             mj_fullM(m, M.data(), d->qM); benchmark::DoNotOptimize(M.data()))
}
void mj_fd(benchmark::State& st, Bench* b) {
  const MjInputs in(*b);
  mjModel* m = b->mj->m;
  mjData* d = b->mj->d;
  RODYN_LOOP(in.load(d, s, true, false, true); mj_forward(m, d); benchmark::DoNotOptimize(d->qacc))
}

// ---- registration and the ratio table --------------------------------------------------------

using Fn = void (*)(benchmark::State&, Bench*);

void reg(Bench* b, const char* op, const char* lib, Fn fn) {
  benchmark::RegisterBenchmark((b->name + "/" + op + "/" + lib).c_str(), fn, b);
}

void register_all() {
  for (auto& up : benches()) {
    Bench* b = up.get();
    reg(b, "fk", "rodyn", rodyn_fk);
    if (b->mj) reg(b, "fk", "mujoco", mj_fk);
    reg(b, "fk_tip", "rodyn", rodyn_fk_tip);
    if (b->kdl_chain) reg(b, "fk_tip", "kdl", kdl_fk_tip);
    reg(b, "jac_tip", "rodyn", rodyn_jac_tip);
    if (b->kdl_chain) reg(b, "jac_tip", "kdl", kdl_jac_tip);
    if (b->mj) reg(b, "jac_tip", "mujoco", mj_jac_tip);
    reg(b, "id", "rodyn", rodyn_id);
    if (b->kdl_chain) reg(b, "id", "kdl", kdl_chain_id);
    if (b->kdl && !b->kdl_chain) reg(b, "id", "kdl_tree", kdl_tree_id);
    if (b->mj) reg(b, "id", "mujoco", mj_id);
    reg(b, "nle", "rodyn", rodyn_nle);
    if (b->kdl_chain) reg(b, "nle", "kdl", kdl_nle);
    if (b->mj) reg(b, "nle", "mujoco", mj_nle);
    reg(b, "M", "rodyn", rodyn_M);
    if (b->kdl_chain) reg(b, "M", "kdl", kdl_M);
    if (b->mj) reg(b, "M", "mujoco", mj_M);
    reg(b, "fd", "rodyn", rodyn_fd);
    if (b->mj) reg(b, "fd", "mujoco", mj_fd);
  }
}

// Console output as usual; remembers the median (or the single run) CPU time of each
// benchmark in ns.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::vector<std::string> order;
  std::map<std::string, double> ns;

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const bool take = (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") ||
                        (r.run_type == Run::RT_Iteration && r.repetitions <= 1);
      if (!take || r.error_occurred) continue;
      const std::string name = r.run_name.function_name;
      if (!ns.count(name)) order.push_back(name);
      ns[name] = r.GetAdjustedCPUTime() * multiplier(r.time_unit);  // CPU time: shared machine
    }
  }

  static double multiplier(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kSecond: return 1e9;
      case benchmark::kMillisecond: return 1e6;
      case benchmark::kMicrosecond: return 1e3;
      default: return 1.0;
    }
  }

  void print_table() const {
    std::printf("\n%-14s %-8s %10s   %s\n", "model", "op", "rodyn ns", "peer: ns (rodyn/peer)");
    for (const std::string& name : order) {
      const std::size_t a = name.find('/'), c = name.rfind('/');
      if (name.substr(c + 1) != "rodyn") continue;
      const std::string key = name.substr(0, c);
      std::printf("%-14s %-8s %10.0f  ", name.substr(0, a).c_str(),
                  name.substr(a + 1, c - a - 1).c_str(), ns.at(name));
      for (const char* lib : {"kdl", "kdl_tree", "mujoco"}) {
        const auto it = ns.find(key + "/" + lib);
        if (it != ns.end())
          std::printf(" %s: %.0f (%.2f)", lib, it->second, ns.at(name) / it->second);
      }
      std::printf("\n");
    }
  }
};

}  // namespace
}  // namespace rodyn

int main(int argc, char** argv) {
  rodyn::setup();
  rodyn::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  rodyn::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_table();
  benchmark::Shutdown();
  return 0;
}
