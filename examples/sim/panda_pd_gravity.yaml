# Panda (9 dof incl. fingers) regulated to a set-point by PD + gravity compensation:
# tau = Kp (q* - q) - Kd u + g(q). The joint error decays (Lyapunov V = ½uᵀMu + ½eᵀKp e).
name: panda_pd_gravity
model: ../../../shared/models/panda.urdf
base: fixed
initial:
  q: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02]
controller:
  type: pd_gravity
  kp: [400, 400, 400, 400, 40, 40, 40, 20, 20]   # N·m/rad (wrist joints: 12 N·m limit)
  kd: [40, 40, 40, 40, 4, 4, 4, 1, 1]
  settle_time: 2.0            # tracking statistics after this time
reference:
  q: [0.3, -0.5, 0.2, -2.0, 0.2, 1.8, 0.5, 0.03, 0.03]
duration: 3.0
dt: 1.0e-3
integrator: rk4
