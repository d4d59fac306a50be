# Seed 001 (Lu et al., 2023), section 3.2: the paper's own crushing simulation - a single straight
# tooth of the crushing roller (config/implements/single_tooth.yaml) turning at 274 r/min on its
# shaft while it travels at 1.26 m/s for 1 s through a 1500 x 500 x 300 mm bin of bonded soil
# (the paper's EDEM bin, 900 000 spheres of 3 mm there; here grains of 8 mm). Soil and bond
# parameters as printed in its tables 2 and 3: Hertz-Mindlin with bonding, soil-soil restitution 0.6,
# static friction 0.6, rolling friction 0.4; soil-tooth 0.6 / 0.6 / 0.05; bonds 4000 / 5500 N/m3,
# 4000 / 9000 Pa, bonded particle size 14 mm (disc radius 7 mm). Not printed, assumed as in the
# subsoiler-roller scene: particle density 2650 kg/m3, shear modulus 1e7 Pa; the tooth's depth:
# the roller's largest working depth, 140 mm (80-140 mm; the field's mean was 145 mm).
scenario: single_tooth_crushing
kind: tillage
description: Seed 001's single crushing tooth through a bonded soil bin.

materials:
  - {name: soil, density: 2650, shear_modulus: 1.0e7, poisson: 0.3}
  - {name: steel, density: 7800, shear_modulus: 7.9e10, poisson: 0.3}
interactions:
  - {pair: [soil, soil], restitution: 0.6, friction: 0.6, rolling_friction: 0.4}
  - {pair: [soil, steel], restitution: 0.6, friction: 0.6, rolling_friction: 0.05}
# rolling_friction is EDEM's mu_r (docs/contact_models.md); epsd holds a resting grain where the
# constant torque lets it creep at this mu_r (config/scenarios/subsoiler_roller.yaml).
contact_model: {normal: hertz, cohesion: none, damping: hertz_mindlin, tangential: mindlin, rolling: epsd}
time_step: {max_impact_speed: 8.0}   # tooth tip: 274 r/min x 0.25 m = 7.2 m/s
guard: {max_overlap_fraction: 0.6}

bin: {length: 1.5, width: 0.5, depth: 0.3, wall_material: steel}
particles: {material: soil, count: 52400, radius_mean: 0.008, radius_std: 0.0008, seed: 31}
bed:
  layers:
    - {name: topsoil, material: soil, depth: [0.0, 0.14]}
    - {name: subsoil, material: soil, depth: [0.14, 1.0]}
  layers_per_batch: 6
  # A bond ends by stress or once its pair parts beyond break_ratio x (ri + rj); the paper prints no
  # contact radius or breaking stretch. Formed at 1.05 x the touching distance (below that, settling
  # alone parts touching pairs). The breaking stretch is chosen by make calibrate
  # (config/calibration/calibration.yaml, docs/calibration.md): the ratio at which this tooth at
  # table 5's centre point (32 deg, 25 mm, 1.6 m/s) breaks the zone's bonds at the mean of the paper's
  # five centre runs, 97.39 %. Swept at the standard profile (2026-12-24): 99.1 +-0.9 % at 1.1,
  # 97.2 +-2.2 % at 1.2, 78.4 +-9.0 % at 2.0 (1.5 stopped at the overlap guard); crossing at 1.19.
  # The control with no tool in the bin bounds it from below (tooth_bond_survival).
  bonds: {normal_stiffness: 4000, shear_stiffness: 5500, critical_normal_stress: 4000, critical_shear_stress: 9000, disc_radius: 0.007,
          formation_ratio: 1.05, ends_with_contact: true, break_ratio: 1.19}

machine:
  tractor: ../machine/tractor.yaml
  implement: ../../urdf/single_tooth.urdf
  speed_kmh: 4.536              # 1.26 m/s
  ramp_time: 0.1
  start: [0.0, 0.0, 0.0]        # x is replaced: the tooth starts behind the rear wall
  depth_control: {mode: position, working_depth: 0.14}   # the bottom of the tooth's working circle
  pto_rpm: 540
  drives: [{joint: tooth_rotor_joint, gear_ratio: 1.9708}]   # 540 / 274 r/min

metrics:
  # The work zone: the band the tooth sweeps (its 25 mm plus a grain on either side) down to its
  # depth, along the stretch it has passed in the steady part of the pass. The paper's count, bonds
  # broken over bonds formed (82 496 / 86 838), is read over the zone's bonds here (bonds_in_zone;
  # docs/validation.md says why); the share of the zone's grains that lost a bond (eq 24) and the
  # mass share of clods under 5 cm (the field's metric) beside it.
  crushing_rate: {x: [0.25, 0.75], y: [-0.03, 0.03], depth: [0.0, 0.14], count: bonds_in_zone, clod_sizes: [0.05]}
  steady_fraction: 0.5
  wall_clearance: 0.2

# 1 s of travel as the paper's; the tooth throws soil back, so the rear wall opens as it enters.
run: {settle_time: 1.5, rest_kinetic_energy: 1.0e-6, tillage_time: 1.0, control_period: 0.005, output_interval: 0.01, open_rear_wall: true,
      stop_before_wall: 0.1}

profiles:
  quick:
    particles: {count: 15500, radius_mean: 0.012, radius_std: 0.0012}
  standard: {}
  fine:
    particles: {count: 124000, radius_mean: 0.006, radius_std: 0.0006}
  ci:                           # rostest size (checks the plumbing, not the paper)
    bin: {length: 1.0}
    particles: {count: 2000, radius_mean: 0.02, radius_std: 0.002}
    run: {tillage_time: 0.5}
    metrics: {crushing_rate: {x: [0.2, 0.5], y: [-0.05, 0.05], depth: [0.0, 0.14]}}
