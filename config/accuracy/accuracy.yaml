# make accuracy (tools/accuracy.py): each scenario at several resolutions - particle size (with the
# count that fills the same bin) and time-step fraction - the finest as the reference, and each
# headline metric's relative error against the wall time of the run.
# A level is a profile of the scenario plus optional `set` overrides; `radius` is the mean particle
# radius it runs at (the abscissa of the convergence order). Levels are listed coarse to fine; the
# last one is the reference. They run level by level across the scenarios (every scenario's
# coarse level first, the finest levels last).
scenarios:
  subsoiler_roller:
    # Not the vertical force: the tine's downward pull and the rollers' support nearly cancel
    # (-38 to +58 N against a 400-750 N draft), so its relative error measures nothing.
    metrics: [draft_force_N_mean, shaft_torque_Nm_mean]
    levels:
      # 19 mm grains settle into the bed with 43 % overlap: the guard is let up to 50 % here.
      - {name: coarse, profile: quick, radius: 0.01875,
         set: {particles: {count: 2670, radius_mean: 0.01875, radius_std: 0.001875}, guard: {max_overlap_fraction: 0.5}}}
      - {name: quick, profile: quick, radius: 0.0125}
      - {name: quick_half_dt, profile: quick, radius: 0.0125, set: {time_step: {rayleigh_fraction: 0.1}}}
      - {name: standard, profile: standard, radius: 0.0095}
      - {name: fine, profile: fine, radius: 0.0066}
  disc_cultivator:
    metrics: [ridge_height_mm, draft_force_N_mean, passive_spin_rad_s_mean]
    levels:
      - {name: coarse, profile: quick, radius: 0.0165,
         set: {particles: {count: 8600, radius_mean: 0.0165, radius_std: 0.00165}}}
      - {name: quick, profile: quick, radius: 0.011}
      - {name: quick_half_dt, profile: quick, radius: 0.011, set: {time_step: {rayleigh_fraction: 0.1}}}
      - {name: standard, profile: standard, radius: 0.008}
  strip_tiller:
    metrics: [draft_force_N_mean, shaft_torque_Nm_mean, surface_flatness_mm, strip_width_mm]
    levels:
      - {name: coarse, profile: quick, radius: 0.01875,
         set: {particles: {count: 2800, radius_mean: 0.01875, radius_std: 0.001875}}}
      - {name: quick, profile: quick, radius: 0.0125}
      - {name: quick_half_dt, profile: quick, radius: 0.0125, set: {time_step: {rayleigh_fraction: 0.1}}}
      - {name: standard, profile: standard, radius: 0.009}
  in_situ_plough:
    metrics: [soil_fall_rate_pct, inversion_pct, draft_force_N_mean]
    levels:
      - {name: coarse, profile: quick, radius: 0.0165,
         set: {particles: {count: 7700, radius_mean: 0.0165, radius_std: 0.00165}}}
      - {name: quick, profile: quick, radius: 0.011}
      - {name: quick_half_dt, profile: quick, radius: 0.011, set: {time_step: {rayleigh_fraction: 0.1}}}
      - {name: standard, profile: standard, radius: 0.008}
      - {name: fine, profile: fine, radius: 0.006}
# Not here: angle_of_repose. With the paper's surface energy the soil does not leave the funnel at
# any grain size the 18 mm outlet passes (docs/validation.md), so its angle is undefined at every
# resolution and there is no error to measure.
within: 0.05     # `standard` should be the cheapest level with every headline metric this close
