# Published multirotor parameter sets (values only), SI units: rad/s for rotor speeds.
# thrust T_i = k_thrust * omega_i^2 ; drag torque Q_i = k_drag * omega_i^2
# Source: /work/shared/vehicles/multirotors.yaml (values copied verbatim), plus the fields
# marked "added" (layout, arm length, inertia, motor time constant) which that file lacks.
# rodyn compiles the same numbers in: multirotor_preset("<name>") (src/aerial/multirotor/multirotor.cpp);
# tests/aerial/multirotor/multirotor_test.cpp checks that this file and the presets agree.
# Body axes: x forward, y left, z up (thrust along +z); inertia about the CoM, kg m^2.
crazyflie:                 # RotorPy's Crazyflie 2.x parameters
  mass: 0.03
  rotors: 4
  k_thrust: 2.3e-8         # N/(rad/s)^2
  k_drag: 7.8e-10          # N m/(rad/s)^2
  omega_max: 2500.0
  layout: quad_x           # added
  arm_length: 0.046        # added: Crazyflie 2.x value as used by RotorPy
  inertia: [1.43e-5, 1.43e-5, 2.89e-5]   # added: diag, RotorPy crazyflie_params
hummingbird:               # RotorPy's AscTec Hummingbird parameters
  mass: 0.5
  rotors: 4
  k_thrust: 5.57e-6
  k_drag: 1.36e-7
  omega_max: 1500.0
  layout: quad_x           # added (assumption)
  arm_length: 0.17         # added: RotorPy hummingbird_params
  inertia: [0.0036, 0.0036, 0.0072]      # added: diag, RotorPy hummingbird_params
firefly:                   # RotorS AscTec Firefly hexacopter
  mass: 1.5                # body; each of 6 rotors adds 0.005
  rotors: 6
  arm_length: 0.215
  rotor_radius: 0.1
  k_thrust: 8.54858e-6
  moment_constant: 0.016   # m, Q_i = moment_constant * T_i
  rotor_drag_coefficient: 0.0176
  rolling_moment_coefficient: 1.0e-6
  omega_max: 838.0
  layout: hexa             # added: rotors at 30 + 60 i degrees (RotorS)
  inertia: [0.0347563, 0.0458929, 0.0977]  # added: diag, RotorS firefly body inertia
  motor_time_constant: 0.0125              # added: RotorS time_constant_up
