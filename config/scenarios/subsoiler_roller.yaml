# Seed 001 (Lu et al., 2023): subsoilers + PTO-driven crushing roller (35 teeth, 32 deg tilt,
# 25 mm edge) + press roller at 1.6 m/s, roller at 294 r/min, in a bonded soil (bonds formed once
# the bed is prepared: 4000 / 5500 N/m3 stiffness per area, 4000 / 9000 Pa critical stresses).
# A 2.0 x 0.5 m bin, periodic across, holds a 0.5 m section of the 2 m machine (the left shank
# near its centre line; machine.periodic_tools: section, so only the tool's part inside the section
# acts). The crushing roller's axis runs 0.8 m behind the tines: the bin is 2 m so that in a 1.3 s
# pass the roller, not only the tines, has worked the crushing zone (x 0.2-0.5 m). The section is
# placed so that no tooth holder crosses its seam (see machine.start; docs/scenarios.md, "What runs
# found", for what a seam-crossing tooth did).
# Not in the paper, assumed: particle density 2650 kg/m3 and shear modulus 1e7 Pa.
scenario: subsoiler_roller
kind: tillage
description: Subsoiler + crushing roller + press roller pass at the seed 001 optimum.

materials:
  - {name: soil, density: 2650, shear_modulus: 1.0e7, poisson: 0.3}
  - {name: steel, density: 7800, shear_modulus: 7.9e10, poisson: 0.3}
interactions:
  - {pair: [soil, soil], restitution: 0.6, friction: 0.6, rolling_friction: 0.4}
  - {pair: [soil, steel], restitution: 0.6, friction: 0.6, rolling_friction: 0.05}
# Rolling: the elastic-plastic spring (epsd), not EDEM's constant torque. With this soil's mu_r of
# 0.4 the constant torque, which flips sign every step in a grain at rest, lets grains creep by a
# distance proportional to the time step (test_friction_rolling: a 10 deg slope it should hold), and
# the draft then follows the time step (docs/scenarios.md, "What runs found"). rolling_friction is EDEM's mu_r in
# both: epsd's cap is EDEM's constant torque mu_r F_n R for equal spheres and at a wall (its rolling
# radius is EDEM's lever, not R* = R/2), so the printed values go in unchanged (docs/contact_models.md).
contact_model: {normal: hertz, cohesion: none, damping: hertz_mindlin, tangential: mindlin, rolling: epsd}
time_step: {max_impact_speed: 8.0}   # tooth tips: 294 r/min x 0.25 m = 7.7 m/s
# The teeth strike grains at up to 7.7 m/s: a grain of this soft soil backed by the bed is pressed
# deep for a step and springs back. The guard, which is there for a run that blows up, is let up to
# 50 %, and the standard profile, whose grains go deeper, up to 60 % (docs/scenarios.md, "What runs
# found").
guard: {max_overlap_fraction: 0.5}

bin: {length: 2.0, width: 0.5, depth: 0.4, wall_material: steel, periodic_y: true}
particles: {material: soil, count: 67000, radius_mean: 0.008, radius_std: 0.0008, seed: 13}
bed:
  layers:
    - {name: topsoil, material: soil, depth: [0.0, 0.2]}
    - {name: plough_pan, material: soil, depth: [0.2, 1.0]}
  layers_per_batch: 6
  # Read in SI units the printed bond (4000 N/m3 per area, 4000 Pa) needs 1 m of stretch to break
  # by stress, so by stress alone it barely breaks. In EDEM a bond belongs to a contact found with
  # the particles' contact radius and ends with it (ends_with_contact); the paper gives no contact
  # radius, so it is chosen by a control with no tool in the bin, not by the crushing rate: the
  # smallest formation_ratio at which the untouched bed (rear wall shut) loses bonds only where its
  # surface grains rattle - below it touching pairs creep apart as the bed settles. The pass's
  # crushing does not depend on the choice (docs/scenarios.md, "What runs found"). The pair parts
  # for good at break_ratio x the touching distance, the ratio this paper's single tooth needs to
  # read its table 5 centre point (config/scenarios/single_tooth_crushing.yaml, docs/calibration.md).
  bonds: {normal_stiffness: 4000, shear_stiffness: 5500, critical_normal_stress: 4000, critical_shear_stress: 9000, disc_radius: 0.007,
          formation_ratio: 1.05, ends_with_contact: true, break_ratio: 1.19}

machine:
  tractor: ../machine/tractor.yaml
  implement: ../../urdf/subsoiler_roller.urdf
  speed_kmh: 5.76
  ramp_time: 0.2
  # The left shank 14.3 mm off the section's centre line: then no tooth holder of the roller
  # crosses a seam (tooth 30 would cross y = +0.25 m), which a section refuses (periodic_tools).
  start: [0.0, -0.5143, 0.0]
  periodic_tools: section        # the whole 2 m machine over a 0.5 m section of it
  depth_control: {mode: float, working_depth: 0.22}   # the press roller sets the depth
  pto_rpm: 540
  drives: [{joint: crushing_roller_joint, gear_ratio: 1.8367}]   # 540 / 294 r/min

metrics:
  # Clear of the soil face that slumps when the rear wall opens: in x 0.2-0.5 m that slump alone,
  # with no tool, reads as crushing (docs/scenarios.md, "What runs found"). The roller has worked
  # 0.5-0.8 m by the pass's end.
  crushing_rate: {x: [0.5, 0.8], y: [-0.2, 0.2], depth: [0.0, 0.12]}
  steady_fraction: 0.4
  # Loads are averaged until the front is one working depth short of the front wall: the soil a
  # tool fails reaches about a depth ahead of it, and the wall would hold it (the tine's working depth).
  wall_clearance: 0.22

# The pass ends where the load window does: a working depth short of the front wall. Nearer, the
# 220 mm deep tine at 1.6 m/s presses the soil ahead of it into the wall, past the stability guard.
run: {settle_time: 1.5, rest_kinetic_energy: 1.0e-6, tillage_time: 1.3, control_period: 0.005, output_interval: 0.01, open_rear_wall: true,
      stop_before_wall: 0.22}

profiles:
  quick:
    particles: {count: 18000, radius_mean: 0.0125, radius_std: 0.00125}
  standard:
    guard: {max_overlap_fraction: 0.6}
  fine:
    particles: {count: 120000, radius_mean: 0.0066, radius_std: 0.00066}
  ci:                           # rostest size (checks the plumbing, not the paper): the 1 m bin
    bin: {length: 1.0}
    particles: {count: 2200, radius_mean: 0.02, radius_std: 0.002}
    run: {tillage_time: 0.5}
