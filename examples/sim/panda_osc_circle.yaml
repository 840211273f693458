# Panda TCP on a 10 cm radius horizontal circle (2 turns, period 2 s, 0.5 s smooth start and
# stop) by operational space control, with a null-space posture task holding the start pose.
name: panda_osc_circle
model: ../../../shared/models/panda.urdf
base: fixed
initial:
  q: &q0 [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02]
controller:
  type: osc
  frame: panda_hand_tcp
  omega: 30.0                 # task K_p = 900, K_d = 60 (critical damping)
  posture: {q0: *q0, kp: 25, kd: 10}
  settle_time: 1.0
reference:
  start_q: *q0                # the circle starts at the TCP's initial position
  path: {type: circle, normal: [0, 0, 1], e0: [1, 0, 0], radius: 0.10, period: 2.0,
         turns: 2, ramp: 0.5}
duration: 5.0
dt: 1.0e-3
integrator: rk4
