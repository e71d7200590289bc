# The CI suite: dep and vph on the three scenario families, 12 trials each (72 runs).
# Each trial draws the family parameters from the ranges below, jitters the start pose and
# the obstacles, and seeds the LiDAR and odometry noise from its own seed (docs/suites.md).
# Baseline: scenarios/baselines/ci.yaml. Run: depbench suite scenarios/suites/ci.yaml -j 2
name: ci
seed: 20240601
trials: 12
wall_budget_s: 60
scenarios:
  - family: u_shape
    params:
      width: [2.2, 2.8]
      depth: [2.6, 3.2]
  - family: l_corridor
    params:
      width: [1.7, 2.2]
      leg1_length: [4.0, 5.0]
  - family: clutter
    params:
      count: [6, 10]
planners:
  - dep
  - vph
vary:
  start: {x: 0.1, y: 0.1, theta: 0.1}
  obstacles: {x: 0.05, y: 0.05}
  sensor_noise: true
  odometry_noise: true
