# ANYmal trots on rigid ground under the whole-body hierarchical QP (controller whole_body_qp):
# a periodic gait swings the diagonal pairs (LF + RH, then LH + RF; period 0.5 s, duty 0.6, so
# each swing lasts 0.2 s with 0.05 s on four feet between), each swing aimed at a Raibert
# foothold from the measured CoM velocity and landing early where the ground is met; the CoM
# follows the commanded 0.4 m/s (ramped over 1 s), for 20 s at full speed, then the robot
# stops and brings its CoM back over its feet. Hard level: equations of motion, stance feet
# held, 4-facet friction cones (μ = 0.6), torque limits; then CoM + base orientation + swing
# feet; then the posture; then the least contact force.
name: anymal_trot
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
  gait:
    start: 0.5
    end: 22.5
    period: 0.5
    duty: 0.6
    phase: [0, 0.5, 0.5, 0]     # LF, LH, RF, RH: a trot
    height: 0.08
    velocity: [0.4, 0]
    ramp: 1.0
environment:
  model: rigid
  planes:
    - {name: ground, point: [0, 0, 0], normal: [0, 0, 1], mu: 0.8}
  contacts:
    - {frame: LF_FOOT}
    - {frame: LH_FOOT}
    - {frame: RF_FOOT}
    - {frame: RH_FOOT}
duration: 24.5
dt: 1.0e-3
outputs:
  log: true
  plots: true
