scenario: disc_cultivator
kind: tillage
description: Disc cultivator pass over potato ridges with seedlings and weeds at the
  seed 003 optimum.
materials:
- name: soil
  density: 2650
  shear_modulus: 5.0e6
  poisson: 0.3
- name: steel
  density: 7850
  shear_modulus: 7.9e10
  poisson: 0.3
- name: plant
  density: 1000
  shear_modulus: 3.7e5
  poisson: 0.3
interactions:
- pair:
  - soil
  - soil
  restitution: 0.51
  friction: 0.65
  rolling_friction: 0.13
  surface_energy: 0.46
- pair:
  - soil
  - steel
  restitution: 0.3
  friction: 0.5
  rolling_friction: 0.05
- pair:
  - soil
  - plant
  restitution: 0.3
  friction: 0.5
  rolling_friction: 0.05
- pair:
  - plant
  - steel
  restitution: 0.3
  friction: 0.4
  rolling_friction: 0.05
- pair:
  - plant
  - plant
  restitution: 0.3
  friction: 0.4
contact_model:
  normal: hertz
  cohesion: jkr
  damping: hertz_mindlin
  tangential: mindlin
  rolling: constant_torque
time_step:
  max_impact_speed: 3.0
guard:
  max_overlap_fraction: 0.6
bin:
  length: 3.3
  width: 0.9
  depth: 0.5
  wall_material: steel
  periodic_y: true
particles:
  material: soil
  count: 74000
  radius_mean: 0.012
  radius_std: 0.0012
  seed: 19
bed:
  layers:
  - name: topsoil
    material: soil
    depth:
    - 0.0
    - 0.1
  - name: subsoil
    material: soil
    depth:
    - 0.1
    - 1.0
  layers_per_batch: 6
  ridges:
    spacing: 0.9
    height: 0.15
    crest_width: 0.2
    furrow_width: 0.2
    crest_y: 0.0
    depth_from: crest
markers:
  x:
  - 0.6
  - 2.0
  seedlings:
    spacing: 0.159
    height: 0.175
    root_depth: 0.06
    material: plant
  weeds:
    per_m2: 100
    depth: 0.025
    seed: 7
  rules:
    weed_uprooted_beyond: 0.03
    weed_buried_under: 0.02
    seedling_uprooted_beyond: 0.02
    seedling_buried_fraction: 0.5
machine:
  tractor: config/machine/tractor.yaml
  implement: urdf/disc_cultivator.urdf
  speed_kmh: 4.6
  ramp_time: 0.2
  start:
  - 0.0
  - 0.45
  - 0.0
  tool_links:
  - unit_3
  - disc_3_left
  - disc_3_right
  - depth_wheel_3
  periodic_tools: repeat
  depth_control:
    mode: float
    working_depth: 0.13
  bearing_friction: 0.5
metrics:
  surface:
    x:
    - 0.6
    - 2.0
    y:
    - -0.45
    - 0.45
    stations: 8
    samples: 91
  steady_fraction: 0.4
  wall_clearance: 0.13
run:
  settle_time: 1.5
  rest_kinetic_energy: 1.0e-05
  tillage_time: 2.6
  control_period: 0.01
  output_interval: 0.01
  stop_before_wall: 0.15
  rest_after_pass:
    min_time: 0.3
    max_time: 1.5
