# Seed 000's angle-of-repose rig with its calibrated greenhouse loam: funnel 120 mm at the top,
# 18 mm outlet, 133 mm high, outlet 150 mm above the base plate; the soil flows out freely until
# the heap stops growing; the heap's slope is measured at 3 azimuths (paper: 39 deg measured,
# 37.75 deg in EDEM with this parameter set). The paper gives no particle size; the outlet passes
# 7.5 diameters of the 1.2 mm grains below.
scenario: angle_of_repose
kind: repose
description: Funnel discharge onto a plate; heap slope at three azimuths.

materials:
  - {name: soil, density: 2650, shear_modulus: 1.0e6, poisson: 0.3}
  - {name: steel, density: 7850, shear_modulus: 7.9e10, poisson: 0.3}

interactions:
# Seed 000 printed 4.19 J/m2 for EDEM's grains, whose size it does not give; at the grains this
# outlet passes a twentieth of it (0.2 J/m2) already arches the outlet (docs/validation.md). The
# rolling friction is the printed 0.051 (EDEM's constant torque on each grain's own spin is our
# constant_torque since 2026-12-18); the surface energy is ours, from a sweep on this rig at its
# standard profile (1.2 mm grains) on those laws: the most cohesive soil swept that flows out
# (docs/scenarios.md, "What runs found"): 36.9 deg against the measured 39 deg. The soil
# calibrated on the old rolling law (0.25 J/m2, rolling friction 0.1) arches this outlet on the
# new one. surface_energy_radius carries the surface energy to other grain sizes; surface_energy
# is EDEM's JKR gamma.
  - {pair: [soil, soil], restitution: 0.282, friction: 0.629, rolling_friction: 0.051, surface_energy: 0.15,
     surface_energy_radius: 0.0012}
  - {pair: [soil, steel], restitution: 0.3, friction: 0.5, rolling_friction: 0.05}

contact_model: {normal: hertz, cohesion: jkr, damping: hertz_mindlin, tangential: mindlin, rolling: constant_torque}
# The calibration holds at this default step (20 % of the Rayleigh time) only: at half of it the
# outlet arches from the start and no heap forms (docs/accuracy.md).
time_step: {max_impact_speed: 2.0}
# The column in the closed funnel and the fall onto the plate press grains into each other on this
# 1 MPa soil. The guard, there for a run that blows up, stops only beyond 40 % (max_overlap_pct reported).
guard: {max_overlap_fraction: 0.4}

bin: {length: 0.5, width: 0.5, depth: 0.4, wall_material: steel}   # the base plate and far walls
# flow_time caps the run; it ends when the heap rests.
funnel: {top_diameter: 0.120, outlet_diameter: 0.018, height: 0.133, outlet_height: 0.150, material: steel, flow_time: 10.0}

# The coarsest grains the 18 mm outlet passes freely (7.5 diameters; at 1.8 mm, five, it nearly jams
# even without cohesion), as many as make a heap about 15 grains high. The profiles keep this heap's
# volume and change the grain size (docs/accuracy.md).
particles: {material: soil, count: 12000, radius_mean: 0.0012, radius_std: 0.00012, seed: 21}

run:
  settle_time: 0.5              # filling settles in the closed funnel at most this long
  rest_kinetic_energy: 1.0e-9   # J per particle: the heap has stopped growing
  output_interval: 0.02

profiles:
  # 6.4 diameters across the outlet: the flow stops and starts as arches form and break, so the
  # heap may still creep at the 12 s cap (heap_rested says; docs/scenarios.md, "What runs found").
  quick:
    particles: {count: 7560, radius_mean: 0.0014, radius_std: 0.00014}
    funnel: {flow_time: 12.0}
  standard: {}
  # The angle is not converged in grain size (docs/accuracy.md).
  fine:
    particles: {count: 20736, radius_mean: 0.0010, radius_std: 0.00010}
    funnel: {flow_time: 12.0}
  ci:                           # rostest size (checks the plumbing, not the paper): the paper's
    # surface energy holds grains this coarse in the funnel, so this heap is cohesionless. The
    # outlet is 4.5 of these grains wide: the flow takes 2 s to empty the funnel (a heap still being
    # fed gives no slope to fit, since the funnel wall is banded).
    particles: {count: 1200, radius_mean: 0.002, radius_std: 0.0002}
    funnel: {flow_time: 2.0}
    run: {settle_time: 0.3}
    interactions:
      - {pair: [soil, soil], restitution: 0.282, friction: 0.629, rolling_friction: 0.051}
      - {pair: [soil, steel], restitution: 0.3, friction: 0.5, rolling_friction: 0.05}
