# DEP alone and its ablations on the barn suite's 300 worlds (the same seed, entries and
# trials as barn.yaml, so world for world the same runs). Results: docs/results.md
# ("BARN-style worlds", "What each addition does"). Run:
#   depbench suite scenarios/suites/barn_dep.yaml -j 2 --no-png
# The worlds, as in barn.yaml: BARN-style worlds (docs/suites.md, "barn"): the 300-world design of Perille et al. 2020,
# "Benchmarking Metric Ground Navigation" (SSRR 2020): initial fill 0.15, 0.20, 0.25, 0.30 times
# 2, 3, 4 smoothing steps, 25 worlds each, at the family's default scale 1.6 for our 0.8 m robot.
# Every parameter is fixed per entry and each world comes from the suite seed, the entry's name
# and the trial (sim::Rng, our own transforms), so the 300 worlds are the same on every machine.
# The worlds are BARN's in kind, not the BARN dataset's files. Sensor and odometry noise are on,
# the start is not jittered (BARN's start is fixed). Results: docs/results.md ("BARN-style worlds").
name: barn_dep
seed: 20200830
trials: 25
# Runs take 0.1-2 s of wall clock; 120 s only catches a hang.
wall_budget_s: 120
scenarios:
  - family: barn
    name: barn_f15_s2
    params: {fill: 0.15, smoothing: 2}
  - family: barn
    name: barn_f15_s3
    params: {fill: 0.15, smoothing: 3}
  - family: barn
    name: barn_f15_s4
    params: {fill: 0.15, smoothing: 4}
  - family: barn
    name: barn_f20_s2
    params: {fill: 0.20, smoothing: 2}
  - family: barn
    name: barn_f20_s3
    params: {fill: 0.20, smoothing: 3}
  - family: barn
    name: barn_f20_s4
    params: {fill: 0.20, smoothing: 4}
  - family: barn
    name: barn_f25_s2
    params: {fill: 0.25, smoothing: 2}
  - family: barn
    name: barn_f25_s3
    params: {fill: 0.25, smoothing: 3}
  - family: barn
    name: barn_f25_s4
    params: {fill: 0.25, smoothing: 4}
  - family: barn
    name: barn_f30_s2
    params: {fill: 0.30, smoothing: 2}
  - family: barn
    name: barn_f30_s3
    params: {fill: 0.30, smoothing: 3}
  - family: barn
    name: barn_f30_s4
    params: {fill: 0.30, smoothing: 4}
planners:
  - dep
  - {label: dep_recovery, planner: dep, recovery: backup}
  - {label: dep_recovery_turn, planner: dep, recovery: turn}
  - {label: dep_no_footprint, planner: dep, params: {eps_floor: 0.35}}
  - {label: dep_free_way, planner: dep, params: {turn_free_way: true}}
  # Issue 18, second round (docs/dep.md, "Dead ends", "Backing out", "Progress"): each
  # addition off alone, and all three off (dep as it was before them).
  - {label: dep_no_backout, planner: dep, params: {backout_distance: 0}}
  - {label: dep_no_dead_end, planner: dep, params: {dead_end_weight: 0}}
  - {label: dep_no_progress, planner: dep, params: {progress_slack: -1}}
  - {label: dep_round1, planner: dep, params: {backout_distance: 0, dead_end_weight: 0, progress_slack: -1}}
  # Issue 18, third round (docs/dep.md, "Repeated visits", "Dwelling", "Braking", "Stopping
  # before a turn", "Keeping a turn's target"): each switched alone, and all five off (the
  # second round's dep).
  - {label: dep_no_visit_count, planner: dep, params: {visit_cap: 1}}
  - {label: dep_no_dwell, planner: dep, params: {dwell_time: 0}}
  - {label: dep_no_brake, planner: dep, params: {brake_time: 0}}
  - {label: dep_no_stop_turn, planner: dep, params: {stop_before_turn: false}}
  - {label: dep_no_turn_keep, planner: dep, params: {turn_keep_distance: 0}}
  - {label: dep_round2, planner: dep, params: {visit_cap: 1, dwell_time: 0, brake_time: 0, stop_before_turn: false, turn_keep_distance: 0}}
  # The global guide (docs/guide.md): dep steering to a carrot on a grid path.
  - {label: dep_guided, planner: dep, guide: grid}
  - label: dep_paper
    planner: dep
    recovery: none
    guide: none
    params: {reach_margin: -1, goal_line_of_sight: false, visit_weight: 0, commit_bonus: 0,
             eps_floor: 0.35, turn_free_way: false, half_plane_gaps: false, keep_last: false,
             fallback_turn: false, rotate_in_place_angle: 3.141592653589793,
             goal_reached_radius: 0, dead_end_weight: 0, backout_distance: 0,
             progress_slack: -1, visit_cap: 1, dwell_time: 0, brake_time: 0,
             stop_before_turn: false, turn_keep_distance: 0}
vary:
  sensor_noise: true
  odometry_noise: true
