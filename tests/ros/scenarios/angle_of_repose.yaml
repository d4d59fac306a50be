# Expectations of tests/ros/test_scenario_run.cpp for the repose rig at its ci profile (no
# machine: no TF tree and no wrenches, the soil state and the metrics only).
scenario: angle_of_repose
control_period: 0.01
frames: []
wrench_links: []
bag_topics: [/clock, /soil/height_map, /soil_dem/metrics]
# Present and finite; their values are checked by the unit tests and make validate.
metric_keys: [particles, steps, sim_time_s, wall_time_s, real_time_factor, angle_of_repose_deg]
# A bound the rig sets: the soil flows out of the funnel.
metric_ranges:
  discharged_pct: [1, 100]            # cohesionless at CI size: the soil must flow out
