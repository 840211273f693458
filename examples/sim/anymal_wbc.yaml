# ANYmal under the whole-body hierarchical QP (controller whole_body_qp) on rigid ground: it
# stands, moves its CoM over the triangle of three feet, lifts its left front foot, steps it
# 5 cm forward on a 6 cm high arc and sets it down, brings its CoM back, and takes a 15 N·s
# sideways push at its base (0.5 m/s on its 30 kg). Hard level: equations of motion, stance
# feet held, 4-facet friction cones (μ = 0.6), torque limits; then CoM + base orientation +
# swing foot; then the posture; then the least contact force.
name: anymal_wbc
model: ../../../shared/models/anymal.urdf
base: floating
initial:
  q: [0, 0, 0.487214, 1, 0, 0, 0,
      0, 0.4, -0.8,   0, -0.4, 0.8,   0, 0.4, -0.8,   0, -0.4, 0.8]   # LF, LH, RF, RH
controller:
  type: whole_body_qp
  feet: [LF_FOOT, LH_FOOT, RF_FOOT, RH_FOOT]
  mu: 0.6
  cone_facets: 4
  gains: {com: 8, base: 10, swing: 30, posture: 4}
  com:
    - {t: 0.8, offset: [-0.05, -0.06, 0.0]}
    - {t: 2.6, offset: [-0.05, -0.06, 0.0]}
    - {t: 3.4, offset: [0.0, 0.0, 0.0]}
  swings:
    - {foot: LF_FOOT, start: 1.2, end: 1.8, height: 0.06, step: [0.05, 0, 0]}
pushes:
  - {t: 4.0, frame: base, impulse: [0, 15, 0]}
environment:
  model: rigid
  planes:
    - {name: ground, point: [0, 0, 0], normal: [0, 0, 1], mu: 0.8}
  contacts:
    - {frame: LF_FOOT}
    - {frame: LH_FOOT}
    - {frame: RF_FOOT}
    - {frame: RH_FOOT}
duration: 5.5
dt: 1.0e-3
outputs:
  log: true
  plots: true
