# Every bundled scenario, 20 trials each, for docs/results.md ("how many of 20 seeds
# succeed per scenario", issue 3). Nothing is jittered: trials differ only in their seed,
# which draws the LiDAR range noise; odometry has no tick noise by default. Run:
#   depbench suite scenarios/suites/bundled.yaml -j 2 --out out/bundled
name: bundled
seed: 1
trials: 20
wall_budget_s: 600
scenarios:
  - file: ../open_field.yaml
  - file: ../single_obstacle.yaml
  - file: ../u_shape.yaml
  - file: ../l_corridor.yaml
  - file: ../clutter.yaml
  - file: ../paper_4_1_course.yaml
  - file: ../paper_4_2_corridor.yaml
planners:
  - dep
  # DEP as the paper writes it: no reachability test on the evasion points (docs/dep.md).
  - {label: dep_paper, planner: dep, params: {reach_margin: -1}}
  - vph
  - vph_noclip
  - direct
vary:
  sensor_noise: true
  odometry_noise: true
