# Seed 002 (Sun et al., 2022): strip rotary tiller with shallow subsoilers at 3.6 km/h, rotor
# 240 r/min, double-helix blades, 150 mm tillage depth, in a bonded paddy soil compacted to
# 1.54 g/cm3. A 1.8 x 0.6 m bin is one strip pitch: a 300 mm strip with its subsoiler and half of
# each 300 mm gap; its side walls stand in the untilled gaps, where no blade reaches. The rotor's
# axis runs 0.75 m behind the subsoiler tips, so the bin is long enough for the whole rotor (axis
# plus 0.25 m blades and the soil it throws back) to pass the metric zones at x 0.2-0.5 m before
# the tips near the front wall (a shorter bin left the zones untilled: docs/scenarios.md).
# Seed 002 prints its bond parameters only as ranges; seed 001's are used. Particle density
# 2650 kg/m3 (the bulk density 1540 kg/m3 needs solid grains denser than 1540 / 0.64).
scenario: strip_tiller
kind: tillage
description: Strip tiller pass at the seed 002 optimum.

materials:
  - {name: soil, density: 2650, shear_modulus: 2.0e7, poisson: 0.35}
  - {name: steel, density: 7850, shear_modulus: 7.9e10, poisson: 0.3}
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
time_step: {max_impact_speed: 7.0}   # blade tips: 240 r/min x 0.25 m = 6.3 m/s
# The rotor throws grains into the soil face at 6 m/s tip speed and presses some deep for a step or
# two (docs/scenarios.md, "What runs found"); the guard, there for a run that blows up, stops beyond 75 %.
# The subsoiler tips run 3 mm above the floor, under the 7 mm grains: on the tiled standard bed a
# grain pinched between a tip and the floor reached 55 % at 0.21 s, and with the guard at 60 %, 60.7 %
# at 1.67 s (the deepest of the whole pass was 43 % on the bed poured whole), so the guard at 50 or
# 60 % stopped a run that was not blowing up.
guard: {max_overlap_fraction: 0.75}

bin: {length: 1.8, width: 0.6, depth: 0.4, wall_material: steel}
particles: {material: soil, count: 103300, radius_mean: 0.007, radius_std: 0.0007, seed: 17}
bed:
  layers:
    - {name: topsoil, material: soil, depth: [0.0, 0.15]}
    - {name: subsoil, material: soil, depth: [0.15, 1.0]}
  # Poured and compacted as one 0.3 m block of the bin's length, laid six times end to end
  # (docs/performance.md, "Beds"); the plate holds at the target before it withdraws.
  layers_per_batch: 6
  tiles: 6
  compaction: {target_bulk_density: 1540, plate_speed: 0.1}
  # Seed 001's bond as printed, read as EDEM does: it ends with its contact, found at 1.05 times
  # the touching distance (config/scenarios/subsoiler_roller.yaml): read by stress alone the
  # printed bond barely breaks. Its breaking stretch is seed 001's too: the ratio its single tooth
  # needs to read table 5's centre point (config/scenarios/single_tooth_crushing.yaml), carried
  # unchanged - the rotor's crushing rate is then a prediction, not a fit. A control with no tool in
  # the bin checks that this denser bed loses bonds only at its rear face, outside the crushing zone
  # (docs/scenarios.md, "What runs found").
  bonds: {normal_stiffness: 4000, shear_stiffness: 5500, critical_normal_stress: 4000, critical_shear_stress: 9000, disc_radius: 0.007,
          formation_ratio: 1.05, ends_with_contact: true, break_ratio: 1.19}   # break_ratio: docs/calibration.md

machine:
  tractor: ../machine/tractor.yaml
  implement: ../../urdf/strip_tiller.urdf
  speed_kmh: 3.6
  ramp_time: 0.2
  start: [0.0, -0.3, 0.0]        # strip 3 of 4 on the bin's centre line
  depth_control: {mode: position, working_depth: 0.22}   # subsoiler tips; the rotor works 150 mm
  pto_rpm: 540
  drives: [{joint: rotor_joint, gear_ratio: 2.25}]        # 540 / 240 r/min

metrics:
  crushing_rate: {x: [0.2, 0.5], y: [-0.15, 0.15], depth: [0.0, 0.15]}
  # Flatness over the worked strip (eq 35). The strip width is the paper's field reading, the
  # distance between the strip's furrow walls: on the grains that started at half the rotor's
  # working depth (75 mm), the walls between worked (moved more than two radii, or lost a bond) and
  # unworked soil at five stations (metrics::find_strip_walls).
  surface: {x: [0.2, 0.5], y: [-0.3, 0.3], flatness_y: [-0.15, 0.15], stations: 5, samples: 61, wall_depth: 0.075}
  steady_fraction: 0.4
  # Loads are averaged until the front is one working depth short of the front wall: the soil a
  # tool fails reaches about a depth ahead of it, and the wall would hold it (the rotor's working depth).
  wall_clearance: 0.15

# The pass ends where the loads' window does, one working depth short of the front wall: nearer,
# the rotor presses the soil it throws ahead into the wall, past the guard.
run: {settle_time: 1.5, rest_kinetic_energy: 1.0e-6, tillage_time: 1.8, control_period: 0.005, output_interval: 0.01, open_rear_wall: true,
      stop_before_wall: 0.15}

profiles:
  quick:
    particles: {count: 17100, radius_mean: 0.0125, radius_std: 0.00125}
    bed: {tiles: 4}             # blocks of 0.45 m: ten grains long up to 22 mm radius
  standard: {}
  fine:
    particles: {count: 135000, radius_mean: 0.0063, radius_std: 0.00063}
  ci:                           # rostest size, no compaction (checks the plumbing, not the paper)
    bin: {length: 1.0}
    particles: {count: 2600, radius_mean: 0.02, radius_std: 0.002}
    # 2600 grains of 20 mm under the rotor: a pass's deepest overlap swings between beds alike
    # (28, 32, 35 and 55 % of a radius in four runs, docs/performance.md), so the guard here stops
    # only a run that blows up.
    guard: {max_overlap_fraction: 0.75}
    bed: {tiles: 1, compaction: {target_bulk_density: 1300}}   # below the poured density: no pressing
    run: {tillage_time: 0.5}
