# In-situ inversion plough body, seed 000 (Liu et al., 2024), the optimised body.
# Lengths in m, angles in degrees. The generator refuses values outside the paper's screening
# and optimisation ranges (table 4, tables 7-8), naming the range.
kind: in_situ_plough
hitch: {lower_pin_spread: 0.825, mast_height: 0.610}   # ISO 730 cat II
steel_density: 7850.0
plough:
  width: 0.278392              # d, 228-312 mm
  share_angle_deg: 40.522      # theta0, 35-45
  cutting_angle_deg: 23.211    # epsilon, 23-30
  lift_angle_deg: 26.0         # gamma, 19.52-29.06
  opening: 0.180               # l, 140-190 mm
  neck_length: 0.090           # L1 (15.41 % of L)
  chest_length: 0.300          # L2 (51.37 %)
  wing_length: 0.194           # L3 (33.22 %); L = 584 mm, 525.6-642.4
  plate_thickness: 0.008
  mesh_stations: 48
  mesh_columns: 12
