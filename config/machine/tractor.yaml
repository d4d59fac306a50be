# A 55-75 kW two-wheel-drive tractor (the papers' Dongfanghong-75 class) with a rear three-point
# hitch of ISO 730 category II. Axes: the hitch numbers are in the tractor's side plane, x rearward
# of the rear axle, z above the ground (m, rad).
# Standardised (ISO 730 cat II, as tabulated in implement manuals citing ISO 730-1): lower hitch
# point spread 825 mm, lower pin diameter 28 mm, mast height 610 mm, lower-link convergence
# 1800-2400 mm ahead of the lower pins. Not standardised, chosen as typical of this class and
# checked by tests/unit/test_tractor_hitch.cpp (monotone lift, mast near vertical at work): pivot
# positions and link lengths below.
kind: tractor
tractor:
  hitch:
    lower_link_pivot: [0.25, 0.42]
    top_link_pivot: [0.35, 0.95]
    rockshaft: [0.0, 1.10]
    lower_link_length: 0.85
    top_link_length: 0.74
    mast_height: 0.610
    lift_arm_length: 0.30
    lift_rod_length: 0.72
    lift_rod_attach: 0.40
    rockshaft_min: -0.75
    rockshaft_max: 0.60
    lower_pin_spread: 0.825
    lower_link_pivot_spread: 0.48
    pin_diameter: 0.028
  wheelbase: 2.3
  track: 1.6
  rear_wheel_radius: 0.75
  front_wheel_radius: 0.5
  rear_wheel_width: 0.4
  front_wheel_width: 0.25
  pto_height: 0.6
  pto_rear: 0.15
  mass: 3200.0
