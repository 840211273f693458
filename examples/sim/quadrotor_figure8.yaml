# Hummingbird tracking a figure-eight (x amplitude 1 m, y 0.5 m, 8 s period, peak speed
# ≈ 0.9 m/s) with the jerk feed-forward of the body rates (differential flatness).
name: quadrotor_figure8
vehicle:
  type: multirotor
  preset: hummingbird
reference:
  type: figure8
  center: [0.0, 0.0, 1.0]
  amplitude: 1.0
  period: 8.0
controller:
  type: position
  settle_time: 8.0               # statistics over the second lap
duration: 16.0
dt: 1.0e-3
