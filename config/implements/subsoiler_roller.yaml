# Subsoiler + crushing roller + press roller, seed 001 (Lu et al., 2023), optimum teeth.
kind: subsoiler_roller
hitch: {lower_pin_spread: 0.825, mast_height: 0.610}
steel_density: 7800.0          # 65Mn tooth steel (seed 001)
subsoiler_roller:
  tooth_tilt_deg: 32.0         # theta, 27-37
  tooth_edge: 0.025            # L0, 20-30 mm
  roller_diameter: 0.5         # working (tooth tip) diameter
  teeth: 35                    # straight teeth on one helix
  tooth_length: 0.188          # 58 mm in the holder, 130 mm cutting
  tooth_in_holder: 0.058
  roller_width: 2.0
  shaft_diameter: 0.089
  shaft_length: 2.075
  subsoiler_spacing: 1.0
  subsoiler_depth: 0.22        # breaks the plough pan at 200-250 mm
  roller_depth: 0.12           # 80-140 mm
  press_roller_diameter: 0.3
  press_roller_teeth: 12
  mesh_segments: 48
