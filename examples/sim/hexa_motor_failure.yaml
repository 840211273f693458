# Firefly hexacopter (RotorS parameters, alternating spins) hovering at 2 m loses rotor 0 at
# t = 2 s. The fault-aware allocation (cascaded generalized inverse) keeps thrust, roll and
# pitch exact with the five remaining rotors — the opposite rotor (3) drops to ~0 — but the
# yaw moment of the lost clockwise rotor cannot be cancelled within the rotor limits without
# giving up tilt, so yaw is released (alloc:yaw_scale = 0): position is held, yaw is not.
# Set `known: false` to see what an allocation unaware of the fault does (drift).
name: hexa_motor_failure
vehicle:
  type: multirotor
  preset: firefly
reference:
  type: hover
  position: [0.0, 0.0, 2.0]
faults:
  - {t: 2.0, rotor: 0, efficiency: 0.0, known: true, detect_delay: 0.0}
controller:
  type: position
  settle_time: 4.0
duration: 10.0
dt: 1.0e-3
