# A 2 kg cube pushed at 1.5 m/s along the top of a 30 cm step (a world box, an obstacle), μ = 0.3:
# it slides, decelerating at μ g = 2.94 m/s², tips over the step's edge, falls, lands on the
# ground on its corners and comes to rest. Rigid contacts on its eight corners against both the
# step's faces (nearest-point normals: the edge is a contact too) and the ground plane.
name: box_off_a_step
model: ../models/box.urdf
base: floating
initial:
  q: [-0.3, 0.0, 0.4, 1.0, 0.0, 0.0, 0.0]  # on the step's top face (z = 0.3)
  u: [1.5, 0.0, 0.0, 0.0, 0.0, 0.0]
controller:
  type: none
environment:
  model: rigid
  mu: 0.3
  planes:
    - {name: ground, point: [0, 0, 0], normal: [0, 0, 1]}
  obstacles:
    - {name: step, position: [-0.5, 0.0, 0.15], size: [1.0, 1.0, 0.3]}
  boxes:
    - {name: cube, body: box, size: [0.2, 0.2, 0.2]}
duration: 2.0
dt: 1.0e-3
outputs:
  log: true
  plots: true
