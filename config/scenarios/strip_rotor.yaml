# Seed 002 (Sun et al., 2022), section 4.2: the paper's own crushing simulation - the strip rotary
# mechanism (带状旋耕机构: rotor and blades) alone, 150 mm deep, at the optimum (3.6 km/h, 240 r/min,
# double helix), in the bonded paddy soil of config/scenarios/strip_tiller.yaml. The same tiller
# (urdf/strip_tiller.urdf) with its rotor as the only tool (machine.tool_links), in one strip pitch
# of the same 1.8 x 0.6 m bin. The paper ran 12 s of travel with grains down to 2 mm radius; here the
# rotor passes the metric zones in 1.8 s with grains of 7 mm.
# Seed 002 prints its bond parameters only as ranges; seed 001's are used. Particle density
# 2650 kg/m3 (the bulk density 1540 kg/m3 needs solid grains denser than 1540 / 0.64).
scenario: strip_rotor
kind: tillage
description: The strip tiller's rotor alone at the seed 002 optimum.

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
# two (docs/scenarios.md, "What runs found"). The guard, there for a run that blows up, stops beyond
# 75 %, as the strip tiller's with the same rotor: with seed 001's breaking stretch (1.19) the blades
# pressed a grain to 50.4 % at standard and 53.6-54.3 % at quick, past the 50 % it had.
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
  depth_control: {mode: position, working_depth: 0.22}   # the depth reference (the subsoilers' tips); the rotor works 150 mm
  pto_rpm: 540
  drives: [{joint: rotor_joint, gear_ratio: 2.25}]        # 540 / 240 r/min
  tool_links: [rotor]            # the rotary mechanism alone: no subsoilers

metrics:
  # Eq 34: the grains of the work zone (the strip to the rotor's depth) with a broken bond over the
  # zone's grains; beside it the other counts and the mass share of clods under 40 mm (NY/T 499).
  crushing_rate: {x: [0.2, 0.5], y: [-0.15, 0.15], depth: [0.0, 0.15], count: grains_in_zone, clod_sizes: [0.04]}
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
    # 16 mm grains: at 20 mm the blades press a grain thrown behind the bin past the guard
    particles: {count: 5000, radius_mean: 0.016, radius_std: 0.0016}
    bed: {tiles: 1, compaction: {target_bulk_density: 1300}}   # below the poured density: no pressing
    run: {tillage_time: 1.0}   # the rotor, 0.5 m behind the subsoilers' place, enters the bin at 0.5 s
