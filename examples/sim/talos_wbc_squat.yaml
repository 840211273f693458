# TALOS under the whole-body hierarchical QP on its two soles (6-D contacts: friction cone on
# the force, centre of pressure inside the 20 × 10 cm sole, torsion): it balances, squats
# 10 cm and comes back up, then takes a 20 N·s sideways push at its base (0.22 m/s on 90 kg).
# In the simulator each sole is a thin box whose bottom corners touch the ground.
name: talos_wbc_squat
model: ../../../shared/models/talos_reduced.urdf
base: floating
initial:
  # knees bent 0.5 rad (hip and ankle pitch -0.25), soles on the ground
  q: [0, 0, 1.061133, 1, 0, 0, 0,
      0, 0, -0.25, 0.5, -0.25, 0,    0, 0, -0.25, 0.5, -0.25, 0,
      0, 0,
      0, 0, 0, 0, 0, 0, 0, 0,    0, 0, 0, 0, 0, 0, 0, 0,
      0, 0]
controller:
  type: whole_body_qp
  feet: [left_sole_link, right_sole_link]
  contact: surface
  mu: 0.6
  sole: {half_length: 0.1, half_width: 0.05, torsion_mu: 0.01}
  com:
    - {t: 1.5, offset: [0, 0, -0.10]}
    - {t: 2.1, offset: [0, 0, -0.10]}
    - {t: 3.3, offset: [0, 0, 0]}
pushes:
  - {t: 3.5, frame: base_link, impulse: [0, 20, 0]}
environment:
  model: rigid
  planes:
    - {name: ground, point: [0, 0, 0], normal: [0, 0, 1], mu: 0.8}
  boxes:
    - {name: left_sole, frame: left_sole_link, offset: [0, 0, 0.005], size: [0.2, 0.1, 0.01]}
    - {name: right_sole, frame: right_sole_link, offset: [0, 0, 0.005], size: [0.2, 0.1, 0.01]}
duration: 4.5
dt: 1.0e-3
outputs:
  log: true
  plots: true
