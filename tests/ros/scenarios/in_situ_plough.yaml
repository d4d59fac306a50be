# Expectations of tests/ros/test_scenario_run.cpp for in_situ_plough at its ci profile: depth held at 200 mm by position control.
scenario: in_situ_plough
control_period: 0.01   # the scenario's run.control_period: one wrench per tick
frames: [base_link, implement_hitch, plough_body, depth_reference, rear_wheel_left]
wrench_links: [plough_body]
bag_topics: [/clock, /tf, /tf_static, /joint_states, /implement/draft, /soil/height_map, /metrics/online, /soil_dem/metrics, /soil_dem/wrench/plough_body]
# Present and finite; their values are checked by the unit tests and make validate.
metric_keys: [particles, steps, sim_time_s, wall_time_s, real_time_factor, vertical_force_N_mean, lateral_force_N_mean, tillage_depth_stability_pct, power_kW_mean, soil_fall_rate_pct, inversion_pct]
# Bounds the scene sets: the depth its hitch or wheels hold, and the draft's sign.
metric_ranges:
  draft_force_N_mean: [0, 2.0e+4]       # the soil pulls the implement back
  tillage_depth_mm_mean: [199, 201]   # position control at 200 mm
