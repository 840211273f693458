// Motion tasks (include/rodyn/wbc/motion_task.hpp).
//   frame:     e = [r_des − r; log(C_des C_IFᵀ)], ẇ* = a_ref + K_d (v_ref − v) + K_p e      (1)
//   CoM:       J_com = A_G,lin / m,  J̇_com u = (Ȧ_G u)_lin / m                           (2)
//   posture:   J = S,  ẇ* = K_p (q_des − q)_j − K_d u_j                                   (3)
#include "rodyn/wbc/motion_task.hpp"

#include <cmath>

#include "rodyn/core/check.hpp"
#include "rodyn/core/error.hpp"
#include "rodyn/dynamics/centroidal.hpp"
#include "rodyn/kinematics/frames.hpp"
#include "rodyn/kinematics/jacobian.hpp"
#include "rodyn/math/rotation_vector.hpp"

namespace rodyn {

namespace {

void check_task(const MotionTask& task, int rows, int nv, const char* what) {
  if (task.rows() != rows || task.J.cols() != nv || task.dJ_u.size() != rows ||
      task.dw.size() != rows)
    throw SizeError(std::string(what) + " task '" + task.name + "': sized " +
                    std::to_string(task.rows()) + "×" + std::to_string(task.J.cols()) +
                    ", expected " + std::to_string(rows) + "×" + std::to_string(nv));
}

void check_gains(const MotionTaskGains& g, int rows, const std::string& task) {
  if (g.K_p.size() != rows || g.K_d.size() != rows)
    throw SizeError("task '" + task + "': gains for " + std::to_string(g.K_p.size()) + "/" +
                    std::to_string(g.K_d.size()) + " rows, expected " + std::to_string(rows));
}

int actuated(const Model& model) {
  int n = model.nv;
  for (int i = 1; i < model.nbodies; ++i)
    if (model.joint_type[i] == JointType::FreeFlyer) n -= 6;
  return n;
}

}  // namespace

MotionTask::MotionTask(std::string n, int rows, int nv) : name(std::move(n)) { resize(rows, nv); }

void MotionTask::resize(int rows, int nv) {
  J = Eigen::MatrixXd::Zero(rows, nv);
  J6 = Matrix6X::Zero(6, nv);
  dJ_u = dw = Eigen::VectorXd::Zero(rows);
  weight = Eigen::VectorXd::Ones(rows);
}

double MotionTask::residual(const Eigen::Ref<const Eigen::VectorXd>& du) const {
  return (J * du + dJ_u - dw).norm();
}

MotionTaskGains MotionTaskGains::uniform(int rows, double omega, double zeta) {
  if (rows < 1) throw DomainError("task gains: rows must be >= 1");
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw DomainError("task gains: the frequency must be a finite value > 0");
  if (!(zeta >= 0.0) || !std::isfinite(zeta))
    throw DomainError("task gains: the damping ratio must be a finite value >= 0");
  MotionTaskGains g;
  g.K_p = Eigen::VectorXd::Constant(rows, omega * omega);
  g.K_d = Eigen::VectorXd::Constant(rows, 2.0 * zeta * omega);
  return g;
}

void contact_task(const ContactData& cdata, MotionTask& task) {
  check_task(task, cdata.m, cdata.nv, "contact");
  task.J = cdata.J_c;
  task.dJ_u = cdata.dJ_c_u;
  task.dw.setZero();
}

// (1)
void frame_task(const Model& model, const Data& data, int frame, const Transform& T_des,
                const Vector6& v_ref, const Vector6& a_ref, const MotionTaskGains& gains,
                MotionTask& task) {
  const int k = task.rows();
  if (k != 3 && k != 6)
    throw SizeError("frame task '" + task.name + "': 3 or 6 rows, got " + std::to_string(k));
  check_task(task, k, model.nv, "frame");
  check_gains(gains, k, task.name);
  task.J6.resize(6, model.nv);  // no-op after the first call
  frame_jacobian(model, data, frame, ReferenceFrame::World, task.J6);
  task.J = task.J6.topRows(k);
  const Vector6 dJu = frame_jacobian_rate_times_u(model, data, frame, ReferenceFrame::World);
  task.dJ_u = dJu.head(k);
  const Transform T = frame_placement(model, data, frame);
  const Vector6 v = frame_velocity(model, data, frame, ReferenceFrame::World);
  Vector6 e;
  e << T_des.r - T.r, log_so3(T_des.C * T.C.transpose());
  for (int r = 0; r < k; ++r)
    task.dw[r] = a_ref[r] + gains.K_d[r] * (v_ref[r] - v[r]) + gains.K_p[r] * e[r];
}

void orientation_task(const Model& model, const Data& data, int frame, const Matrix3& C_des,
                      const Vector3& w_ref, const Vector3& dw_ref, const MotionTaskGains& gains,
                      MotionTask& task) {
  check_task(task, 3, model.nv, "orientation");
  check_gains(gains, 3, task.name);
  task.J6.resize(6, model.nv);
  frame_jacobian(model, data, frame, ReferenceFrame::World, task.J6);
  task.J = task.J6.bottomRows<3>();
  task.dJ_u = frame_jacobian_rate_times_u(model, data, frame, ReferenceFrame::World).tail<3>();
  const Matrix3 C = frame_placement(model, data, frame).C;
  const Vector3 w = frame_velocity(model, data, frame, ReferenceFrame::World).tail<3>();
  const Vector3 e = log_so3(C_des * C.transpose());
  for (int r = 0; r < 3; ++r)
    task.dw[r] = dw_ref[r] + gains.K_d[r] * (w_ref[r] - w[r]) + gains.K_p[r] * e[r];
}

// (2)
void com_task(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& u, const Vector3& c_des,
              const Vector3& v_ref, const Vector3& a_ref, const MotionTaskGains& gains,
              MotionTask& task) {
  check_task(task, 3, model.nv, "CoM");
  check_gains(gains, 3, task.name);
  const Vector6 dAu = centroidal_momentum_matrix_rate_times_u(model, data, q, u);
  const Matrix6X& A = centroidal_momentum_matrix(model, data, q);
  const double m = model.total_mass();
  task.J = A.topRows<3>() / m;
  task.dJ_u = dAu.head<3>() / m;
  const Vector3 v_C = task.J * u;
  for (int r = 0; r < 3; ++r)
    task.dw[r] = a_ref[r] + gains.K_d[r] * (v_ref[r] - v_C[r]) +
                 gains.K_p[r] * (c_des[r] - data.com[r]);
}

void centroidal_momentum_task(const Model& model, Data& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& u, const Vector6& h_ref,
                              const Vector6& dh_ref, const MotionTaskGains& gains,
                              MotionTask& task) {
  check_task(task, 6, model.nv, "centroidal momentum");
  check_gains(gains, 6, task.name);
  const Vector6 dAu = centroidal_momentum_matrix_rate_times_u(model, data, q, u);
  task.J = centroidal_momentum_matrix(model, data, q);
  task.dJ_u = dAu;
  const Vector6 h = task.J * u;
  task.dw = dh_ref + gains.K_d.cwiseProduct(h_ref - h);
}

// (3)
void posture_task(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& u,
                  const Eigen::Ref<const Eigen::VectorXd>& q_des, const MotionTaskGains& gains,
                  MotionTask& task) {
  const int n = actuated(model);
  check_task(task, n, model.nv, "posture");
  check_gains(gains, n, task.name);
  check_vector("posture task: q", q, model.nq);
  check_vector("posture task: u", u, model.nv);
  check_vector("posture task: q_des", q_des, model.nq);
  task.J.setZero();
  task.dJ_u.setZero();
  int r = 0;
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] == JointType::FreeFlyer) continue;
    const int iq = model.idx_q[i], iv = model.idx_v[i];
    task.J(r, iv) = 1.0;
    task.dw[r] = gains.K_p[r] * (q_des[iq] - q[iq]) - gains.K_d[r] * u[iv];
    ++r;
  }
}

}  // namespace rodyn
