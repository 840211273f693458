#include "mujoco_harness.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "peer_urdf.hpp"

namespace rodyn {
namespace peers {

MjPeer::MjPeer(MjPeer&& o) noexcept { *this = std::move(o); }

MjPeer& MjPeer::operator=(MjPeer&& o) noexcept {
  std::swap(m, o.m);
  std::swap(d, o.d);
  qpos_of_q = std::move(o.qpos_of_q);
  dof_of_v = std::move(o.dof_of_v);
  body_of = std::move(o.body_of);
  return *this;
}

MjPeer::~MjPeer() {
  if (d) mj_deleteData(d);
  if (m) mj_deleteModel(m);
}

namespace {

// Principal axes of Θ_C: Θ_C = R diag(d) Rᵀ with det R = +1.
void principal_axes(const Matrix3& I, Vector3& d, Eigen::Quaterniond& q) {
  Eigen::SelfAdjointEigenSolver<Matrix3> es(I);
  Matrix3 R = es.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  d = es.eigenvalues();
  q = Eigen::Quaterniond(R);
  q.normalize();
}

}  // namespace

MjPeer make_mujoco(const Model& model, const std::string& urdf_path) {
  std::string xml = strip_visual_collision(read_text(urdf_path));
  if (model.floating_base) xml = add_floating_root(xml, model.body_name[1]);
  // Tiny lower bounds so massless links compile; the exact values are written afterwards.
  const std::size_t robot = xml.find("<robot");
  xml.insert(xml.find('>', robot) + 1,
             "\n  <mujoco><compiler balanceinertia=\"true\" boundmass=\"1e-6\" "
             "boundinertia=\"1e-9\" discardvisual=\"true\"/></mujoco>\n");
  const std::string path = write_temp(xml, model.name, ".urdf");

  char err[1000] = "";
  MjPeer p;
  p.m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  std::remove(path.c_str());
  if (!p.m) throw std::runtime_error("MuJoCo cannot compile " + urdf_path + ": " + err);
  mjModel* m = p.m;

  // ---- coordinates, by joint name -------------------------------------------------------
  p.qpos_of_q.assign(model.nq, -1);
  p.dof_of_v.assign(model.nv, -1);
  for (int i = 1; i < model.nbodies; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, model.joint_name[i].c_str());
    if (j < 0) throw std::runtime_error("MuJoCo has no joint " + model.joint_name[i]);
    const int nq = m->jnt_type[j] == mjJNT_FREE ? 7 : (m->jnt_type[j] == mjJNT_BALL ? 4 : 1);
    const int nv = m->jnt_type[j] == mjJNT_FREE ? 6 : (m->jnt_type[j] == mjJNT_BALL ? 3 : 1);
    if (nq != model.nq_joint[i] || nv != model.nv_joint[i])
      throw std::runtime_error("joint " + model.joint_name[i] + " has another size in MuJoCo");
    for (int k = 0; k < nq; ++k) p.qpos_of_q[model.idx_q[i] + k] = m->jnt_qposadr[j] + k;
    for (int k = 0; k < nv; ++k) p.dof_of_v[model.idx_v[i] + k] = m->jnt_dofadr[j] + k;
  }
  if (m->nq != model.nq || m->nv != model.nv)
    throw std::runtime_error("MuJoCo model of " + model.name + " has other sizes");

  // ---- bodies, by link name; exact inertias ----------------------------------------------
  p.body_of.assign(model.nbodies, -1);
  p.body_of[0] = 0;
  for (int b = 1; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    const auto it = std::find(model.body_name.begin(), model.body_name.end(), name ? name : "");
    const int i = static_cast<int>(it - model.body_name.begin());  // nbodies when not found
    if (i == 0 || i == model.nbodies)
      throw std::runtime_error(std::string("MuJoCo body ") + (name ? name : "?") +
                               " is not a moving rodyn body");
    p.body_of[i] = b;
    const SpatialInertia& I = model.inertia[i];
    m->body_mass[b] = I.mass();
    Vector3 dI = Vector3::Zero();
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    if (I.mass() > 0.0) {
      const Vector3 c = I.com();
      for (int k = 0; k < 3; ++k) m->body_ipos[3 * b + k] = c[k];
      principal_axes(I.inertia_com(), dI, q);
    } else {
      for (int k = 0; k < 3; ++k) m->body_ipos[3 * b + k] = 0.0;
      principal_axes(I.inertia_origin(), dI, q);
    }
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] = dI[k];
    m->body_iquat[4 * b + 0] = q.w();
    m->body_iquat[4 * b + 1] = q.x();
    m->body_iquat[4 * b + 2] = q.y();
    m->body_iquat[4 * b + 3] = q.z();
    m->body_sameframe[b] = 0;
    m->body_simple[b] = 0;
  }
  for (int i = 1; i < model.nbodies; ++i)
    if (p.body_of[i] < 0)
      throw std::runtime_error("rodyn body " + model.body_name[i] + " not in MuJoCo");
  for (int b = 0; b < m->nbody; ++b) m->body_subtreemass[b] = m->body_mass[b];
  for (int b = m->nbody - 1; b > 0; --b)
    m->body_subtreemass[m->body_parentid[b]] += m->body_subtreemass[b];

  // ---- pure rigid-body dynamics --------------------------------------------------------------
  for (int k = 0; k < m->nv; ++k) {
    m->dof_damping[k] = 0.0;
    m->dof_armature[k] = 0.0;
    m->dof_frictionloss[k] = 0.0;
    m->dof_simplenum[k] = 0;
  }
  for (int j = 0; j < m->njnt; ++j) {
    m->jnt_limited[j] = 0;
    m->jnt_stiffness[j] = 0.0;
  }
  m->opt.disableflags |= mjDSBL_CONSTRAINT;
  for (int k = 0; k < 3; ++k) m->opt.gravity[k] = model.gravity[k];

  p.d = mj_makeData(m);
  if (!p.d) throw std::runtime_error("mj_makeData failed");
  return p;
}

void set_state(const Model& model, MjPeer& p, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& u) {
  for (int k = 0; k < model.nq; ++k) p.d->qpos[p.qpos_of_q[k]] = q[k];
  for (int k = 0; k < model.nv; ++k) p.d->qvel[p.dof_of_v[k]] = u[k];
}

void to_dofs(const MjPeer& p, const Eigen::Ref<const Eigen::VectorXd>& x, mjtNum* out) {
  for (std::size_t k = 0; k < p.dof_of_v.size(); ++k)
    out[p.dof_of_v[k]] = x[static_cast<Eigen::Index>(k)];
}

Eigen::VectorXd from_dofs(const MjPeer& p, const mjtNum* x) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(p.dof_of_v.size()));
  for (std::size_t k = 0; k < p.dof_of_v.size(); ++k)
    out[static_cast<Eigen::Index>(k)] = x[p.dof_of_v[k]];
  return out;
}

Eigen::MatrixXd from_jac(const MjPeer& p, const mjtNum* jac) {
  const int nv = p.m->nv;
  Eigen::MatrixXd out(3, nv);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < nv; ++k) out(r, k) = jac[r * nv + p.dof_of_v[k]];
  return out;
}

Eigen::MatrixXd full_mass_matrix(const MjPeer& p) {
  const int nv = p.m->nv;
  std::vector<mjtNum> M(static_cast<std::size_t>(nv) * nv);
  mj_fullM(p.m, M.data(), p.d->qM);
  Eigen::MatrixXd out(nv, nv);
  for (int a = 0; a < nv; ++a)
    for (int b = 0; b < nv; ++b) out(a, b) = M[p.dof_of_v[a] * nv + p.dof_of_v[b]];
  return out;
}

Transform body_pose(const MjPeer& p, int b) {
  Transform T;
  for (int r = 0; r < 3; ++r) {
    T.r[r] = p.d->xpos[3 * b + r];
    for (int c = 0; c < 3; ++c) T.C(r, c) = p.d->xmat[9 * b + 3 * r + c];
  }
  return T;
}

}  // namespace peers
}  // namespace rodyn
