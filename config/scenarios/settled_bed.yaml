# The smallest real thing the DEM core does end to end: pour a bed of soil spheres into a steel
# bin and let it settle under gravity. Reports the packing fraction of the settled bed.
# Stands in as the default scenario until the in-situ plough pass exists.
scenario: settled_bed
kind: settle
description: Pour monodisperse soil spheres into a 0.5 x 0.25 m bin and settle to rest.

materials:
  - {name: soil, density: 2650, shear_modulus: 1.0e6, poisson: 0.3}
  - {name: steel, density: 7850, shear_modulus: 7.9e10, poisson: 0.3}

interactions:
  - {pair: [soil, soil], restitution: 0.3, friction: 0.6, rolling_friction: 0.0}
  - {pair: [soil, steel], restitution: 0.3, friction: 0.5, rolling_friction: 0.0}

contact_model: {normal: hertz, cohesion: none, damping: hertz_mindlin, tangential: mindlin, rolling: none}

time_step: {dt: 1.0e-4, max_impact_speed: 2.0}

bin: {length: 0.5, width: 0.25, depth: 0.3, wall_material: steel}

particles:
  material: soil
  count: 10000
  radius_mean: 0.005
  seed: 7

run:
  settle_time: 3.0
  rest_kinetic_energy: 1.0e-7   # J per particle
  output_interval: 0.02

profiles:
  quick:                        # a 0.15 x 0.15 m column, about 80 mm deep
    bin: {length: 0.15, width: 0.15}
    particles: {count: 2000}
    run: {settle_time: 1.5}
  standard:
    particles: {count: 10000}
  fine:
    particles: {count: 40000, radius_mean: 0.0035}
    time_step: {dt: 7.0e-5}
