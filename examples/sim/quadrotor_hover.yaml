# Hummingbird quadrotor (RotorPy parameters) taking off from the ground to hover at 1 m, then
# holding it: the cascaded position controller with prioritized allocation; rotors with a
# first-order motor lag. Hover rotor speed closed form: ω_h = √(m g / (4 b)).
name: quadrotor_hover
vehicle:
  type: multirotor
  preset: hummingbird
  motor_time_constant: 0.02      # s, first-order motor lag
initial:
  position: [0.0, 0.0, 0.0]
reference:
  type: waypoints
  start: [0.0, 0.0, 0.0]
  points:
    - {t: 2.0, position: [0.0, 0.0, 1.0], yaw: 0.0}
controller:
  type: position
  settle_time: 4.0               # tracking statistics after the climb
duration: 6.0
dt: 1.0e-3
