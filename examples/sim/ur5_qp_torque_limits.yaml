# UR5 tool moved 30 cm in 0.3 s by QP inverse dynamics with the torque limits scaled to
# 40 % of the URDF efforts: the limits bind during the acceleration and braking phases
# (the QP keeps |tau| <= tau_max; the summary's "controller limit time" says how long).
name: ur5_qp_torque_limits
model: ../../../shared/models/ur5_robot.urdf
base: fixed
initial:
  q: &q0 [0.0, -1.2, 1.5, -1.9, -1.57, 0.0]
controller:
  type: qp_inverse_dynamics
  frame: tool0
  omega: 20.0
  posture: {q0: *q0, kp: 25, kd: 10}
  posture_weight: 1.0e-4      # weighted QP: a heavier posture offsets the task
  tau_max_scale: 0.4
  settle_time: 1.0
reference:
  start_q: *q0
  path: {type: line, target: {offset: [0.0, 0.3, 0.0]}, duration: 0.3}
duration: 2.0
dt: 1.0e-3
integrator: semi_implicit_euler
