# barn_jackal.yaml with the Jackal's other usual scanner, a Hokuyo UST-10LX (robots/README.md:
# 270 deg, 0.25 deg, 0.06-10 m, 40 Hz), the laser of the BARN Challenge's Jackal (its run
# script sets JACKAL_LASER_MODEL ust10). The same 300 worlds (same seed, entry names and
# trials), the same planners and speeds; only the scanner differs, set on every entry after
# the robot file (robots/jackal.yaml's other values, its LMS111 noise figure included, stay).
# Results: docs/results.md ("BARN like for like").
# Run: depbench suite scenarios/suites/barn_jackal_ust10.yaml -j 2 --out out/barn_jackal_ust10
#   (2100 runs; 2.8 times barn_jackal's wall time: twice the beams at 1.6 times the rate)
name: barn_jackal_ust10
seed: 20200830
trials: 25
# Runs take up to 6 s of wall clock (median 0.6 s); 120 s only catches a hang.
wall_budget_s: 120
scenarios:
  - family: barn
    name: barn_f15_s2
    params: {fill: 0.15, smoothing: 2, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f15_s3
    params: {fill: 0.15, smoothing: 3, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f15_s4
    params: {fill: 0.15, smoothing: 4, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f20_s2
    params: {fill: 0.20, smoothing: 2, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f20_s3
    params: {fill: 0.20, smoothing: 3, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f20_s4
    params: {fill: 0.20, smoothing: 4, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f25_s2
    params: {fill: 0.25, smoothing: 2, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f25_s3
    params: {fill: 0.25, smoothing: 3, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f25_s4
    params: {fill: 0.25, smoothing: 4, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f30_s2
    params: {fill: 0.30, smoothing: 2, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f30_s3
    params: {fill: 0.30, smoothing: 3, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
  - family: barn
    name: barn_f30_s4
    params: {fill: 0.30, smoothing: 4, scale: 1.0, robot_radius: 0.333, time_limit: 100}
    set: {lidar.beams: 1081, lidar.rate_hz: 40, lidar.range_min: 0.06, lidar.range_max: 10}
planners:
  - dep
  - {label: vph, planner: vph, params: {v_max: 0.5}}
  - {label: vph_noclip, planner: vph_noclip, params: {v_max: 0.5}}
  # BARN's own baseline is move_base's DWA (docs/planners/dwa.md lists the differences).
  - {label: dwa, planner: dwa, params: {v_max: 0.5}}
  - vfh_plus
  - ftg
  - direct
  # The global guide (docs/guide.md), as in barn.yaml.
  - {label: dep_guided, planner: dep, guide: grid}
  - {label: vph_guided, planner: vph, guide: grid, params: {v_max: 0.5}}
  - {label: dwa_guided, planner: dwa, guide: grid, params: {v_max: 0.5}}
  - {label: vfh_plus_guided, planner: vfh_plus, guide: grid}
  - {label: ftg_guided, planner: ftg, guide: grid}
  - {label: direct_guided, planner: direct, guide: grid}
robots:
  - ../../robots/jackal.yaml
vary:
  sensor_noise: true
  odometry_noise: true
