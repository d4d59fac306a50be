# Expectations of tests/ros/test_scenario_run.cpp for disc_cultivator at its ci profile (unit 3 in a periodic bin).
scenario: disc_cultivator
control_period: 0.01   # the scenario's run.control_period: one wrench per tick
frames: [base_link, implement_hitch, disc_3_left, disc_1_right, depth_wheel_5]
wrench_links: [unit_3, disc_3_left, disc_3_right, depth_wheel_3]
bag_topics: [/clock, /tf, /tf_static, /joint_states, /implement/draft, /soil/height_map, /soil/markers, /metrics/online, /soil_dem/metrics, /soil_dem/wrench/unit_3]
# Present and finite; their values are checked by the unit tests and make validate.
metric_keys: [particles, steps, sim_time_s, wall_time_s, real_time_factor, vertical_force_N_mean, lateral_force_N_mean, tillage_depth_stability_pct, power_kW_mean, ridge_height_mm, weeding_rate_pct, seedling_injury_pct, passive_spin_rad_s_mean]
# Bounds the scene sets: the depth its hitch or wheels hold, and the draft's sign.
metric_ranges:
  draft_force_N_mean: [0, 2.0e+4]       # the soil pulls the implement back
  tillage_depth_mm_mean: [129, 131]   # the depth wheels' 130 mm
