# Solo12 (2.5 kg) trots on rigid ground under the whole-body hierarchical QP (controller
# whole_body_qp): diagonal pairs FL + HR, then FR + HL, period 0.3 s, duty 0.6, 4 cm swings
# aimed at Raibert footholds; the CoM follows the commanded 0.3 m/s (ramped over 1 s) for 20 s
# at full speed, then the robot stops and brings its CoM back over its feet.
name: solo12_trot
model: ../../../shared/models/solo12.urdf
base: floating
initial:
  q: [0, 0, 0.22295, 1, 0, 0, 0,
      0, 0.8, -1.6,   0, 0.8, -1.6,   0, -0.8, 1.6,   0, -0.8, 1.6]   # FL, FR, HL, HR
controller:
  type: whole_body_qp
  feet: [FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT]
  mu: 0.6
  cone_facets: 4
  gains: {com: 8, base: 10, swing: 30, posture: 4}
  gait:
    start: 0.5
    end: 22.5
    period: 0.3
    duty: 0.6
    phase: [0, 0.5, 0.5, 0]     # FL, FR, HL, HR: a trot
    height: 0.04
    velocity: [0.3, 0]
    ramp: 1.0
environment:
  model: rigid
  planes:
    - {name: ground, point: [0, 0, 0], normal: [0, 0, 1], mu: 0.8}
  contacts:
    - {frame: FL_FOOT}
    - {frame: FR_FOOT}
    - {frame: HL_FOOT}
    - {frame: HR_FOOT}
duration: 24.5
dt: 1.0e-3
outputs:
  log: true
  plots: true
