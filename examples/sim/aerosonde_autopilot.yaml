# Aerosonde UAV under the successive-loop-closure autopilot (Beard & McLain ch. 6): trimmed at
# 25 m/s and 100 m, then an altitude change, a course change and an airspeed change.
name: aerosonde_autopilot
vehicle:
  type: fixed_wing
  preset: aerosonde
trim:
  airspeed: 25.0
initial:
  altitude: 100.0
  heading_deg: 0.0
controller:
  type: autopilot
  settle_time: 0.0
commands:
  - {t: 2.0, altitude: 120.0}
  - {t: 25.0, course_deg: 90.0}
  - {t: 45.0, airspeed: 30.0}
duration: 60.0
dt: 0.005
min_altitude: 5.0
