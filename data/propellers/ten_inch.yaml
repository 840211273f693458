# A representative 10-inch (0.254 m) two-blade fixed-pitch propeller for small multirotors:
# linear taper and twist chosen to resemble a 10x4.5 slow-fly propeller (pitch/diameter ≈ 0.45
# at 75 % radius), with a generic low-Reynolds airfoil polar. Illustrative geometry, NOT a
# manufacturer's data set: use it to exercise `rodyn prop`, not to size a real vehicle.
name: ten_inch
radius: 0.127          # m
hub_radius: 0.0127     # m (10 % root cut-out)
blades: 2
blade:
  chord: [0.024, 0.012]      # m, root → tip (linear)
  twist_deg: [30.0, 9.0]     # deg from the rotor plane, root → tip (linear)
airfoil:
  lift_slope: 5.7            # 1/rad (finite-thickness, low Re)
  alpha0_deg: -3.0           # cambered section
  cd0: 0.012
  cd2: 1.0                   # 1/rad^2
  alpha_dmin_deg: 1.0
  alpha_stall_deg: 14.0
  stall: saturate
bemt:
  n_annuli: 60
  tip_loss: true
air_density: 1.225
