# Expectations of tests/ros/test_scenario_run.cpp for the repose rig at its ci profile (no
# machine: no TF tree and no wrenches, the soil state and the metrics only).
scenario: angle_of_repose
control_period: 0.01
frames: []
wrench_links: []
bag_topics: [/clock, /soil/height_map, /soil_dem/metrics]
metric_ranges:
  particles: [100, 1.0e+7]
  steps: [1, 1.0e+9]
  sim_time_s: [0.1, 100]
  wall_time_s: [0, 1.0e+4]
  real_time_factor: [0, 1.0e+3]
  discharged_pct: [1, 100]            # cohesionless at CI size: the soil must flow out
  angle_of_repose_deg: [0, 90]
