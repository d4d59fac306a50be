# Expectations of tests/ros/test_scenario_run.cpp for strip_tiller at its ci profile.
scenario: strip_tiller
control_period: 0.005   # the scenario's run.control_period: one wrench per tick
frames: [base_link, implement_hitch, rotor, subsoiler_4]
wrench_links: [subsoiler_1, rotor]
bag_topics: [/clock, /tf, /tf_static, /joint_states, /implement/draft, /soil/height_map, /metrics/online, /soil_dem/metrics, /soil_dem/wrench/subsoiler_1]
# Present and finite; their values are checked by the unit tests and make validate.
metric_keys: [particles, steps, sim_time_s, wall_time_s, real_time_factor, vertical_force_N_mean, lateral_force_N_mean, tillage_depth_stability_pct, power_kW_mean, crushing_rate_pct, surface_flatness_mm, strip_width_stations_unread, shaft_torque_Nm_mean]
# Bounds the scene sets: the depth its hitch or wheels hold, and the draft's sign.
metric_ranges:
  draft_force_N_mean: [0, 2.0e+4]       # the soil pulls the implement back
  tillage_depth_mm_mean: [219, 221]
