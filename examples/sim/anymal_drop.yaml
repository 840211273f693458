# ANYmal dropped from 20 cm onto rigid ground with its joints free (τ = 0): rigid contacts at
# the feet, the knees (shank origins) and the corners of a box around the base, exact Coulomb
# friction (μ = 0.8), plastic impacts (e = 0). It lands on its feet, folds, falls on its base
# and comes to rest. The log has every pair's force, gap and cone usage and every step's
# solver criteria (Signorini, De Saxcé complementarity, cone violation, residual); the
# summary the worst of them and the steps whose solve stopped short of its tolerance.
name: anymal_drop
model: ../../../shared/models/anymal.urdf
base: floating
initial:
  # standing posture, base 20 cm above the height at which the feet touch (0.48721 m)
  q: [0, 0, 0.68721, 1, 0, 0, 0,
      0, 0.4, -0.8,   0, -0.4, 0.8,   0, 0.4, -0.8,   0, -0.4, 0.8]   # LF, LH, RF, RH
controller:
  type: none
environment:
  model: rigid
  planes:
    - {name: ground, point: [0, 0, 0], normal: [0, 0, 1], mu: 0.8}
  contacts:
    - {frame: LF_FOOT}
    - {frame: LH_FOOT}
    - {frame: RF_FOOT}
    - {frame: RH_FOOT}
    - {frame: LF_SHANK}
    - {frame: LH_SHANK}
    - {frame: RF_SHANK}
    - {frame: RH_SHANK}
  boxes:
    - {name: base, body: base, size: [0.6, 0.24, 0.2]}
duration: 2.0
dt: 1.0e-3
outputs:
  log: true
  plots: true
