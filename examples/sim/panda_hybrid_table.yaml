# Panda pressing its TCP on a table with 10 N while sliding 10 cm along it: hybrid
# force/motion control (force along the table normal, motion in the table plane and all
# rotations). The table is a compliant plane (k = 1e4 N/m) 1 mm above the initial TCP, so
# the TCP starts pressed with the set-point force (10 N = k · 1 mm) and stays at its height.
name: panda_hybrid_table
model: ../../../shared/models/panda.urdf
base: fixed
initial:
  q: &q0 [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02]
controller:
  type: hybrid_force
  frame: panda_hand_tcp
  omega: 30.0
  kf: [1, 1, 1, 1, 1, 1]
  kfi: [0, 0, 5, 0, 0, 0]      # integral force feedback on the normal, 1/s
  df: [0, 0, 20, 0, 0, 0]      # active damping along the normal, N·s/m
  posture: {q0: *q0}
  settle_time: 1.0
reference:
  start_q: *q0
  force: [0, 0, -10]           # exerted on the table, contact axes (= world): pushing down
  sigma_p: [1, 1, 0]           # x, y motion; z force
  sigma_r: [1, 1, 1]
  path: {type: line, target: {offset: [0.10, 0.0, 0.0]}, duration: 2.0}
environment:
  planes:
    - {name: table, point: [0, 0, 0.48787], normal: [0, 0, 1], stiffness: 1.0e4,
       damping: 100, mu: 0.2, friction: regularized}
  contacts:
    - {name: tcp, frame: panda_hand_tcp}
  sensor_frame: panda_hand_tcp
duration: 3.0
dt: 1.0e-3
integrator: rk4
