# A 2 kg cube released on a 25° incline with μ = 0.3 < tan 25° = 0.466: rigid contacts on its
# eight corners, exact Coulomb friction. It slides down at a = g (sin θ − μ cos θ) = 1.479 m/s²
# without tipping (four corners pressed, all on their friction cones).
name: box_incline
model: ../models/box.urdf
base: floating
initial:
  # on the incline: rotated by −25° about y, centre 0.1 m above the plane along its normal
  q: [-0.042262, 0.0, 0.090631, 0.976296, 0.0, -0.216440, 0.0]
controller:
  type: none
environment:
  model: rigid
  planes:
    - {name: incline, point: [0, 0, 0], normal: [-0.422618, 0, 0.906308], mu: 0.3}
  boxes:
    - {name: cube, body: box, size: [0.2, 0.2, 0.2]}
  solver: {tolerance: 1.0e-12}
duration: 1.0
dt: 1.0e-3
outputs:
  log: true
  plots: true
