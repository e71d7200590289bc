# BARN like for like (issues 15, 18; docs/results.md, "BARN like for like"): the 300-world
# design of scenarios/suites/barn.yaml (Perille et al. 2020, "Benchmarking Metric Ground
# Navigation", SSRR 2020: initial fill 0.15, 0.20, 0.25, 0.30 times 2, 3, 4 smoothing steps,
# 25 worlds each) at BARN's own scale, driven by the robot BARN was made for, a Clearpath
# Jackal (robots/jackal.yaml, with its LMS111-like scanner). Our own worlds from the same
# design, not the BARN dataset's files. Sensor and odometry noise on, no start jitter.
#   scale 1.0: cells of 0.15 * 1.0 = 0.15 m, cylinders of 0.15 m diameter, BARN's.
#   robot_radius 0.333: the Jackal's turning disc (hypot(0.254, 0.215)), which gives the robot
#     window k = 2 on 0.15 m cells (2.5 x 0.15 = 0.375 >= 0.333 > 1.5 x 0.15), BARN's own
#     (a 5 x 5 cell window); the Jackal's half-width 0.215 m alone would give k = 1.
#   time_limit 100: BARN's (the challenge's run script stops a run after 100 s); the 10 m
#     from start to goal take 20 s at the Jackal's 0.5 m/s cruise.
# Planners: every label of barn.yaml. One rule for all: each drives at the robot's cruise
# speed, 0.5 m/s. The PD planners (dep, vfh_plus, ftg) get it from the robot file
# (controller.v_com); dwa, vph and vph_noclip have their own top speed (v_max, default 0.225
# m/s, the paper robot's cruise), set here to 0.5. Every length a planner derives from the
# robot (DEP's C_min = width + 2 eps, VPH's enlargement radius, VFH+'s and FTG's r_r, DWA's
# footprint) follows the Jackal; the fixed margins and horizons stay at their defaults
# (docs/results.md says why).
# Run: depbench suite scenarios/suites/barn_jackal.yaml -j 2 --out out/barn_jackal   (2100 runs)
name: barn_jackal
seed: 20200830
trials: 25
# Runs take up to 2 s of wall clock (median 0.2 s); 120 s only catches a hang.
wall_budget_s: 120
scenarios:
  - family: barn
    name: barn_f15_s2
    params: {fill: 0.15, smoothing: 2, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f15_s3
    params: {fill: 0.15, smoothing: 3, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f15_s4
    params: {fill: 0.15, smoothing: 4, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f20_s2
    params: {fill: 0.20, smoothing: 2, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f20_s3
    params: {fill: 0.20, smoothing: 3, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f20_s4
    params: {fill: 0.20, smoothing: 4, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f25_s2
    params: {fill: 0.25, smoothing: 2, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f25_s3
    params: {fill: 0.25, smoothing: 3, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f25_s4
    params: {fill: 0.25, smoothing: 4, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f30_s2
    params: {fill: 0.30, smoothing: 2, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f30_s3
    params: {fill: 0.30, smoothing: 3, scale: 1.0, robot_radius: 0.333, time_limit: 100}
  - family: barn
    name: barn_f30_s4
    params: {fill: 0.30, smoothing: 4, scale: 1.0, robot_radius: 0.333, time_limit: 100}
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
