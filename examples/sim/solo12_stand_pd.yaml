# Solo12 standing on rigid ground for 10 s, its joints held by PD around a crouched posture
# (the law acts on the 12 joints; the base is free): rigid point contacts at the four feet,
# exact Coulomb friction (μ = 0.8). It starts with its feet on the ground, sags under the
# gains and stands; the feet do not drift (velocity-level contacts, no Baumgarte).
name: solo12_stand_pd
model: ../../../shared/models/solo12.urdf
base: floating
initial:
  q: &q0 [0, 0, 0.22295, 1, 0, 0, 0,
          0, 0.8, -1.6,   0, 0.8, -1.6,   0, -0.8, 1.6,   0, -0.8, 1.6]   # FL, FR, HL, HR
controller:
  type: pd
  kp: [0, 0, 0, 0, 0, 0, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5]
  kd: [0, 0, 0, 0, 0, 0, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
reference:
  q: *q0
environment:
  model: rigid
  planes:
    - {name: ground, point: [0, 0, 0], normal: [0, 0, 1], mu: 0.8}
  contacts:
    - {frame: FL_FOOT}
    - {frame: FR_FOOT}
    - {frame: HL_FOOT}
    - {frame: HR_FOOT}
duration: 10.0
dt: 1.0e-3
outputs:
  log: true
  plots: true
