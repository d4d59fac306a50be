# Seed 000's calibration factors (GEMM ranges, Box-Behnken table 2) on the angle-of-repose scene:
#   tillage_doe calibrate-repose --scenario config/scenarios/angle_of_repose.yaml \
#     --factors config/doe/repose_calibration.yaml --target 39 --center 5 --out results/calibration
- {name: surface_energy, low: 4.0, high: 8.0, key: interactions.0.surface_energy}     # J/m2
- {name: restitution, low: 0.15, high: 0.55, key: interactions.0.restitution}
- {name: rolling_friction, low: 0.05, high: 0.10, key: interactions.0.rolling_friction}
- {name: static_friction, low: 0.32, high: 1.16, key: interactions.0.friction}
