# Free swing of the double pendulum: no controller, RK4, 10 s. A passive run: the summary
# reports the energy drift (RK4 with dt = 1 ms: about 2e-6 relative for this chaotic fall).
name: double_pendulum_swing
model: ../../../shared/models/double_pendulum.urdf   # relative to this file
base: fixed
initial:
  q: {joint1: 1.2, joint2: -0.7}   # rad; or a list [1.2, -0.7] in model order
  u: [0.0, 3.0]                    # rad/s
controller:
  type: none
duration: 10.0
dt: 1.0e-3
integrator: rk4
options:
  joint_damping: false   # the URDF's 0.05 N·m·s/rad would dissipate the energy
  energy_check: true
outputs:
  log: true
  plots: true
