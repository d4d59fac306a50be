# Seed 003 (Yi et al., 2020): the disc cultivator at its optimum (0.13 m, 4.6 km/h, adjusting angle
# 52 deg) at the first inter-row pass, as its field test saw it: existing potato ridges 900 mm apart
# (its "90 cm big ridge"), seedlings on the crests and weeds on the flanks and in the furrows. The
# discs turn passively by soil contact. Seed 003 ran no DEM and prints no soil parameters.
# A 3.3 x 0.9 m bin, periodic across, holds one row: the unit works the furrow on the seam, and its
# discs and its neighbour's throw soil onto the ridge on the bin's centre line.
# Reported: seed 003 eq 12's hilling height H1 (ridge_height_mm: the crest's rise over the ridge
# before the pass, agronomic band 50-100 mm), and JB/T 7864-1999's weeding rate (95.2 % at the
# optimum) and seedling injury rate (3.9 %) from the markers' fates.
scenario: disc_cultivator
kind: tillage
description: Disc cultivator pass over potato ridges with seedlings and weeds at the seed 003 optimum.

materials:
  # 5 MPa, not seed 000's 1 MPa: at 1 MPa the discs pressed grains past the guard's 60 % of their
  # radius (docs/scenarios.md, "What runs found").
  - {name: soil, density: 2650, shear_modulus: 5.0e6, poisson: 0.3}
  - {name: steel, density: 7850, shear_modulus: 7.9e10, poisson: 0.3}
  # Seedling stems: green stems about as dense as water; the shear modulus is low enough that the
  # stems' spheres (as wide as the soil's smallest grains) do not shorten the time step.
  - {name: plant, density: 1000, shear_modulus: 3.7e5, poisson: 0.3}
interactions:
# The field's black soil (9.4 % moisture, 892 kPa firmness). Not seed 000's greenhouse loam: the
# soil-soil set is Qi et al. (2025, Sustainability 17(18) 8126), Hertz-Mindlin with JKR calibrated
# by them on pile-angle tests of Northeast China black soil: surface energy 0.46 J/m2 (EDEM's gamma),
# restitution 0.51, static friction 0.65, rolling friction 0.13, for their grains; it is used as
# printed (not calibrated again at our grains: docs/validation.md). Density and the soil-steel set
# are seed 000's (not given for this soil), assumed; the shear modulus is raised (above).
  - {pair: [soil, soil], restitution: 0.51, friction: 0.65, rolling_friction: 0.13, surface_energy: 0.46}
  - {pair: [soil, steel], restitution: 0.3, friction: 0.5, rolling_friction: 0.05}
  - {pair: [soil, plant], restitution: 0.3, friction: 0.5, rolling_friction: 0.05}
  - {pair: [plant, steel], restitution: 0.3, friction: 0.4, rolling_friction: 0.05}
  - {pair: [plant, plant], restitution: 0.3, friction: 0.4}
contact_model: {normal: hertz, cohesion: jkr, damping: hertz_mindlin, tangential: mindlin, rolling: constant_torque}
time_step: {max_impact_speed: 3.0}
guard: {max_overlap_fraction: 0.6}

bin: {length: 3.3, width: 0.9, depth: 0.5, wall_material: steel, periodic_y: true}
particles: {material: soil, count: 74000, radius_mean: 0.012, radius_std: 0.0012, seed: 19}
bed:
  layers:
    - {name: topsoil, material: soil, depth: [0.0, 0.1]}
    - {name: subsoil, material: soil, depth: [0.1, 1.0]}
  layers_per_batch: 6
  # Assumed potato ridges at the first inter-row pass (seed 003 gives the 800-900 mm row spacing
  # only): 150 mm high, a 200 mm flat crest and a 200 mm furrow bottom, flanks at 31 deg (below the
  # soil's repose, so they stand); the poured bed is cut down to this profile and settles again.
  # The working depth is measured from the crests' top (depth_from: crest), as the field sets it
  # with a rule on the ridge: seed 003's 60-150 mm range spans the ridge's height, and a depth from
  # the furrow bottom put the discs 130 mm under it, where the unit pushed the whole crest ahead
  # (docs/scenarios.md, "What runs found"). The metrics' depths are from the furrow bottom.
  ridges: {spacing: 0.9, height: 0.15, crest_width: 0.2, furrow_width: 0.2, crest_y: 0.0, depth_from: crest}

# Seed 003: seedlings 150-200 mm tall, 7 per m2 (rows 900 mm apart: one every 159 mm along the row).
# Weeds: assumed 100 per m2 off the crests (a moderately weedy potato field), each a soil grain whose
# top lies in the top 25 mm. Fates (JB/T 7864-1999 as read here, thresholds assumed): a weed is
# removed when uprooted (its grain moved more than 30 mm) or buried (20 mm more soil over it); a
# seedling is injured when a tool touches its stem, when its root is pulled (across or up) more than 20 mm, or when the
# soil around it rises by more than half its height.
markers:
  x: [0.6, 2.0]
  seedlings: {spacing: 0.159, height: 0.175, root_depth: 0.06, material: plant}
  weeds: {per_m2: 100, depth: 0.025, seed: 7}
  rules: {weed_uprooted_beyond: 0.03, weed_buried_under: 0.02, seedling_uprooted_beyond: 0.02, seedling_buried_fraction: 0.5}

machine:
  tractor: ../machine/tractor.yaml
  implement: ../../urdf/disc_cultivator.urdf
  speed_kmh: 4.6
  ramp_time: 0.2
  start: [0.0, 0.45, 0.0]        # the middle unit (3) on the seam (the furrow), its discs at y = +-0.3
  tool_links: [unit_3, disc_3_left, disc_3_right, depth_wheel_3]
  periodic_tools: repeat         # the one unit acts in every period: its left disc, outside, is unit 2's
  depth_control: {mode: float, working_depth: 0.13}     # the depth wheels, 130 mm below the crests
  bearing_friction: 0.5

metrics:
  # H1 at eight stations over the 1.4 m the whole unit has passed; the profile spans the row.
  surface: {x: [0.6, 2.0], y: [-0.45, 0.45], stations: 8, samples: 91}
  steady_fraction: 0.4
  # Loads are averaged until the front is one working depth short of the front wall: the soil a
  # tool fails reaches about a depth ahead of it, and the wall would hold it (the discs' working depth).
  wall_clearance: 0.13

run: {settle_time: 1.5, rest_kinetic_energy: 1.0e-5, tillage_time: 2.6, control_period: 0.01, output_interval: 0.01,
      stop_before_wall: 0.15, rest_after_pass: {min_time: 0.3, max_time: 1.5}}

profiles:
  quick:
    particles: {count: 37900, radius_mean: 0.015, radius_std: 0.0015}
  standard: {}
  fine:
    particles: {count: 175000, radius_mean: 0.009, radius_std: 0.0009}
  ci:                           # rostest size (checks the plumbing, not the paper)
    bin: {length: 1.6}
    particles: {count: 9000, radius_mean: 0.02, radius_std: 0.002}
    markers: {x: [0.4, 0.8]}
    metrics: {surface: {x: [0.4, 0.8], y: [-0.45, 0.45], stations: 3, samples: 46}}
    run: {tillage_time: 1.0, rest_after_pass: {min_time: 0.05, max_time: 0.2}}
