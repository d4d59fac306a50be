# Strip rotary tiller with shallow subsoilers, seed 002 (Sun et al., 2022).
# arrangement (the paper's factor C): single_helix (-1, multi-section symmetric single helix),
# double_helix (0, multi-section symmetric double helix), one_way_helix (+1).
kind: strip_tiller
hitch: {lower_pin_spread: 0.825, mast_height: 0.610}
steel_density: 7850.0
strip_tiller:
  rotor_radius: 0.25
  strips: 4
  strip_width: 0.3
  gap_width: 0.3
  columns_per_strip: 3         # holder spacing G = strip_width / columns = 100 mm = 2b
  blades_per_plane: 2          # Z
  spiral_r0: 0.171             # side edge rho = r0 + r1 (theta - theta0), eq 24
  spiral_theta0_deg: 23.5
  spiral_rate: 0.025           # r1, m/rad
  bend_angle_deg: 103.0
  bend_height: 0.04
  side_width: 0.04
  blade_thickness: 0.006
  arrangement: double_helix
  subsoiler_depth: 0.22        # 200-280 mm
  tillage_depth: 0.15          # 120-160 mm
  shaft_outer_diameter: 0.08
  shaft_wall: 0.01
  shaft_length: 2.345
  mesh_samples: 16
