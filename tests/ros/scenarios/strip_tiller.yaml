# Expectations of tests/ros/test_scenario_run.cpp for strip_tiller at its ci profile.
scenario: strip_tiller
control_period: 0.005   # the scenario's run.control_period: one wrench per tick
frames: [base_link, implement_hitch, rotor, subsoiler_4]
wrench_links: [subsoiler_1, rotor]
bag_topics: [/clock, /tf, /tf_static, /joint_states, /implement/draft, /soil/height_map, /metrics/online, /soil_dem/metrics, /soil_dem/wrench/subsoiler_1]
# Every tillage run (issue 6): the keys and what is physically possible for them at CI size.
metric_ranges:
  particles: [100, 1.0e+7]
  steps: [1, 1.0e+9]
  sim_time_s: [0.1, 10]
  wall_time_s: [0, 1.0e+4]
  real_time_factor: [0, 1.0e+3]
  draft_force_N_mean: [0, 2.0e+4]       # the soil pulls the implement back
  vertical_force_N_mean: [-2.0e+4, 2.0e+4]
  lateral_force_N_mean: [-2.0e+4, 2.0e+4]
  tillage_depth_mm_mean: [219, 221]
  tillage_depth_stability_pct: [0, 100]
  power_kW_mean: [0, 200]
  crushing_rate_pct: [0, 100]
  surface_flatness_mm: [0, 300]
  # At this size (20 mm grains, the rotor 0.5 s in the bin) whether a station reads the strip's
  # walls depends on the bond and the run (none of five at break_ratio 1.05; one and four at 1.19,
  # headless on one thread and through the node set): the key is checked here, the wall reading by
  # test_strip_walls, its values by make validate.
  strip_width_stations_unread: [0, 5]
  shaft_torque_Nm_mean: [-1.0e+4, 1.0e+4]
