# Every planner with every bundled robot (robots/) on the office floor of a map_server map
# (scenarios/office_map.yaml): the issue-15 check that a real-looking floor plan runs with
# each of them. tests/robots runs trial 0 of every label; docs/results.md has the table.
# Run: depbench suite scenarios/suites/robots.yaml -j 2 --out out/robots
name: robots
seed: 20261221
trials: 5
# Runs take 1 to 20 s of wall clock; only a hang reaches 300 s.
wall_budget_s: 300
scenarios:
  - file: ../office_map.yaml
planners:
  - direct
  - dep
  - vph
  - vph_noclip
  - vph_paper
  - dwa
  - vfh_plus
  - ftg
# Each planner label once per robot: dep.paper, dep.jackal, dep.turtlebot3_burger, ...
robots:
  - ../../robots/paper.yaml
  - ../../robots/jackal.yaml
  - ../../robots/turtlebot3_burger.yaml
vary:
  start: {x: 0.1, y: 0.1, theta: 0.1}
  sensor_noise: true
  odometry_noise: true
