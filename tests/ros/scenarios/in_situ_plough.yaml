# Expectations of tests/ros/test_scenario_run.cpp for in_situ_plough at its ci profile: depth held at 200 mm by position control.
scenario: in_situ_plough
control_period: 0.01   # the scenario's run.control_period: one wrench per tick
frames: [base_link, implement_hitch, plough_body, depth_reference, rear_wheel_left]
wrench_links: [plough_body]
bag_topics: [/clock, /tf, /tf_static, /joint_states, /implement/draft, /soil/height_map, /metrics/online, /soil_dem/metrics, /soil_dem/wrench/plough_body]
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
  tillage_depth_mm_mean: [199, 201]   # position control at 200 mm
  tillage_depth_stability_pct: [0, 100]
  power_kW_mean: [0, 200]
  soil_fall_rate_pct: [0, 300]        # Vb / Va: soil may heap into the box
  inversion_pct: [0, 100]
