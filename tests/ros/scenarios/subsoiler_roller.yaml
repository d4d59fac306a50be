# Expectations of tests/ros/test_scenario_run.cpp for subsoiler_roller at its ci profile.
scenario: subsoiler_roller
control_period: 0.005   # the scenario's run.control_period: one wrench per tick
frames: [base_link, implement_hitch, subsoiler_left, crushing_roller, press_roller]
wrench_links: [subsoiler_left, subsoiler_right, crushing_roller, press_roller]
bag_topics: [/clock, /tf, /tf_static, /joint_states, /implement/draft, /soil/height_map, /metrics/online, /soil_dem/metrics, /soil_dem/wrench/subsoiler_left]
# Present and finite; their values are checked by the unit tests and make validate.
metric_keys: [particles, steps, sim_time_s, wall_time_s, real_time_factor, vertical_force_N_mean, lateral_force_N_mean, tillage_depth_stability_pct, power_kW_mean, crushing_rate_pct, shaft_torque_Nm_mean]
# Bounds the scene sets: the depth its hitch or wheels hold, and the draft's sign.
metric_ranges:
  draft_force_N_mean: [0, 2.0e+4]       # the soil pulls the implement back
  tillage_depth_mm_mean: [219, 221]   # the press roller's float depth, 220 mm
