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

// The URDF compiled by MuJoCo (no <visual>/<collision>, a floating root when the model has one,
// tiny lower bounds so massless links compile; the exact values are written by adopt_model).
mjModel* compile_urdf(const Model& model, const std::string& urdf_path) {
  std::string xml = strip_visual_collision(read_text(urdf_path));
  if (model.floating_base) xml = add_floating_root(xml, model.body_name[1]);
  const std::size_t robot = xml.find("<robot");
  xml.insert(xml.find('>', robot) + 1,
             "\n  <mujoco><compiler balanceinertia=\"true\" boundmass=\"1e-6\" "
             "boundinertia=\"1e-9\" discardvisual=\"true\"/></mujoco>\n");
  const std::string path = write_temp(xml, model.name, ".urdf");

  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  std::remove(path.c_str());
  if (!m) throw std::runtime_error("MuJoCo cannot compile " + urdf_path + ": " + err);
  return m;
}

// The part of make_mujoco common to every peer model in p.m: the index maps, rodyn's exact
// inertias, no damping/armature/friction loss/stiffness/limits, the model's gravity.
void adopt_model(const Model& model, MjPeer& p) {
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
  for (int k = 0; k < 3; ++k) m->opt.gravity[k] = model.gravity[k];
}

}  // namespace

MjPeer make_mujoco(const Model& model, const std::string& urdf_path) {
  MjPeer p;
  p.m = compile_urdf(model, urdf_path);
  adopt_model(model, p);
  p.m->opt.disableflags |= mjDSBL_CONSTRAINT;
  p.d = mj_makeData(p.m);
  if (!p.d) throw std::runtime_error("mj_makeData failed");
  return p;
}

namespace {

// Inserts `text` right after the opening tag of the first element that starts with `open`.
void insert_after_tag(std::string& xml, const std::string& open, const std::string& text) {
  const std::size_t at = xml.find(open);
  if (at == std::string::npos) throw std::runtime_error("no " + open + " in MuJoCo's MJCF");
  xml.insert(xml.find('>', at) + 1, text);
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

}  // namespace

MjPeer make_mujoco_with_contacts(const Model& model, const std::string& urdf_path,
                                 const std::vector<std::string>& foot_frames, double foot_radius,
                                 double mu) {
  // The robot alone, compiled from the URDF: its bodies and joints are the reference.
  MjPeer ref;
  ref.m = compile_urdf(model, urdf_path);
  adopt_model(model, ref);  // the body map of the feet
  char err[1000] = "";
  const std::string saved = write_temp("", model.name, ".xml");
  if (!mj_saveLastXML(saved.c_str(), ref.m, err, sizeof(err))) {
    std::remove(saved.c_str());
    throw std::runtime_error(std::string("mj_saveLastXML: ") + err);
  }
  std::string xml = read_text(saved);
  std::remove(saved.c_str());

  // ---- the contact geometry: a plane z = 0 in the world, a sphere centred at each foot ------
  const std::size_t compiler = xml.find("<compiler");  // the 6-digit inertias must compile
  if (compiler == std::string::npos) throw std::runtime_error("no <compiler> in MuJoCo's MJCF");
  xml.insert(compiler + 9, " balanceinertia=\"true\" boundmass=\"1e-6\" boundinertia=\"1e-9\"");
  const std::string friction = "\" friction=\"" + num(mu) + " 0.005 0.0001\"";
  insert_after_tag(xml, "<worldbody>",
                   "\n    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"0\" "
                   "conaffinity=\"1\" condim=\"3" +
                       friction + "/>");
  std::vector<int> foot_body;
  for (const std::string& f : foot_frames) {
    const Frame& F = model.frames[static_cast<std::size_t>(model.frame_id(f))];
    if (F.body == 0) throw std::runtime_error("foot frame " + f + " is on the world body");
    const int b = ref.body_of[static_cast<std::size_t>(F.body)];
    foot_body.push_back(b);
    insert_after_tag(xml, std::string("<body name=\"") + mj_id2name(ref.m, mjOBJ_BODY, b) + "\"",
                     "\n      <geom name=\"" + f + "\" type=\"sphere\" size=\"" + num(foot_radius) +
                         "\" pos=\"" + num(F.T_BF.r[0]) + " " + num(F.T_BF.r[1]) + " " +
                         num(F.T_BF.r[2]) + "\" contype=\"1\" conaffinity=\"0\" condim=\"3" +
                         friction + "/>");
  }
  const std::string path = write_temp(xml, model.name, ".xml");
  MjPeer p;
  p.m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  std::remove(path.c_str());
  if (!p.m)
    throw std::runtime_error("MuJoCo cannot compile the contact scene: " + std::string(err));
  mjModel* m = p.m;

  // ---- undo the round trip's 6 digits: placements and axes from the URDF compile -----------
  if (m->nbody != ref.m->nbody || m->njnt != ref.m->njnt || m->nq != ref.m->nq)
    throw std::runtime_error("the contact scene has another tree than the URDF");
  for (int b = 0; b < m->nbody; ++b) {
    if (std::string(mj_id2name(m, mjOBJ_BODY, b)) != mj_id2name(ref.m, mjOBJ_BODY, b))
      throw std::runtime_error("the contact scene has another body order than the URDF");
    for (int k = 0; k < 3; ++k) m->body_pos[3 * b + k] = ref.m->body_pos[3 * b + k];
    for (int k = 0; k < 4; ++k) m->body_quat[4 * b + k] = ref.m->body_quat[4 * b + k];
  }
  for (int j = 0; j < m->njnt; ++j)
    for (int k = 0; k < 3; ++k) {
      m->jnt_pos[3 * j + k] = ref.m->jnt_pos[3 * j + k];
      m->jnt_axis[3 * j + k] = ref.m->jnt_axis[3 * j + k];
    }
  for (int k = 0; k < m->nq; ++k) {
    m->qpos0[k] = ref.m->qpos0[k];
    m->qpos_spring[k] = ref.m->qpos_spring[k];
  }
  for (std::size_t i = 0; i < foot_frames.size(); ++i) {
    const int g = mj_name2id(m, mjOBJ_GEOM, foot_frames[i].c_str());
    if (g < 0 || m->geom_bodyid[g] != foot_body[i])
      throw std::runtime_error("foot geom " + foot_frames[i] + " is not on its body");
    const Frame& F = model.frames[static_cast<std::size_t>(model.frame_id(foot_frames[i]))];
    for (int k = 0; k < 3; ++k) m->geom_pos[3 * g + k] = F.T_BF.r[k];
    m->geom_size[3 * g] = foot_radius;
  }

  adopt_model(model, p);
  m->opt.disableflags &= ~mjDSBL_CONSTRAINT;
  m->opt.solver = mjSOL_NEWTON;
  m->opt.cone = mjCONE_ELLIPTIC;
  m->opt.noslip_iterations = 0;
  p.d = mj_makeData(m);
  if (!p.d) throw std::runtime_error("mj_makeData failed");
  mj_setConst(m, p.d);  // invweight0 and the mean inertia (solver scaling) of the exact inertias
  mj_resetData(m, p.d);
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
