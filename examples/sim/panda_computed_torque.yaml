# Panda following a quintic joint trajectory (3 s) with computed torque:
# tau = M (ddq* + Kd de + Kp e) + b + g, critically damped at omega = 20 rad/s.
name: panda_computed_torque
model: ../../../shared/models/panda.urdf
base: fixed
initial:
  q: &q0 [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02]
controller:
  type: computed_torque
  omega: 20.0
  zeta: 1.0
reference:
  trajectory:
    type: quintic
    start: *q0
    goal: [0.8, -0.3, 0.5, -1.8, 0.4, 2.0, 0.2, 0.035, 0.035]
    duration: 3.0
duration: 3.5
dt: 1.0e-3
integrator: rk4
