# Aerosonde UAV (Beard & McLain 2012 parameters, data/vehicles/aerosonde.yaml): trim for steady
# level flight at 25 m/s, then fly 10 s with the trim controls held (open loop). The state
# derivative stays at the trim derivative: max |xdot - xdot*| is reported (and logged).
name: aerosonde_trim
vehicle:
  type: fixed_wing
  preset: aerosonde          # or: file: ../../data/vehicles/aerosonde.yaml
trim:
  airspeed: 25.0             # m/s
  gamma_deg: 0.0             # flight-path angle
  radius: .inf               # straight (a signed radius in m trims a coordinated turn)
initial:
  altitude: 100.0            # m
  heading_deg: 0.0
controller:
  type: open_loop
duration: 10.0
dt: 0.01
