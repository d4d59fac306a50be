# Expectations of tests/ros/test_scenario_run.cpp for single_tooth_crushing at its ci profile.
scenario: single_tooth_crushing
control_period: 0.005   # the scenario's run.control_period: one wrench per tick
frames: [base_link, implement_hitch, tooth_rotor]
wrench_links: [tooth_rotor]
bag_topics: [/clock, /tf, /tf_static, /joint_states, /implement/draft, /soil/height_map, /metrics/online, /soil_dem/metrics, /soil_dem/wrench/tooth_rotor]
# Present and finite; their values are checked by the unit tests and make validate.
metric_keys: [particles, steps, sim_time_s, wall_time_s, real_time_factor, draft_force_N_mean, vertical_force_N_mean, lateral_force_N_mean, tillage_depth_stability_pct, power_kW_mean, crushing_rate_pct, clod_mass_under_50mm_pct, shaft_torque_Nm_mean]
# A bound the scene sets: the depth its hitch holds (a turning tool may push or pull, so no sign).
metric_ranges:
  tillage_depth_mm_mean: [139, 141]   # the tooth's working circle 140 mm deep
