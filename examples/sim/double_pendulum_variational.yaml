# Free swing of the double pendulum with the variational (symplectic in (q, p = M u)) scheme,
# 100 s: the energy error stays in a bounded band (about 4e-2 J of E0 = 0.67 J at dt = 1 ms,
# the same in the first and the last 10 s), where semi-implicit Euler drifts to ~0.7 J and
# RK4's error, tiny, grows secularly. Compare with double_pendulum_swing.yaml (RK4, 10 s).
name: double_pendulum_variational
model: ../../../shared/models/double_pendulum.urdf   # relative to this file
base: fixed
initial:
  q: {joint1: 1.2, joint2: -0.7}   # rad
  u: [0.0, 3.0]                    # rad/s
controller:
  type: none
duration: 100.0
dt: 1.0e-3
integrator: variational
options:
  joint_damping: false   # the URDF's 0.05 N·m·s/rad would dissipate the energy
  energy_check: true
outputs:
  log: true
  plots: true
