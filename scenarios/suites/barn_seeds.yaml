# BARN's protocol on barn.yaml's 300 worlds: each world run with 10 seeds (sensor and odometry
# noise differ, the world does not; docs/suites.md, "Worlds and seeds"), dep and vph: 6000 runs.
# World w of an entry is barn.yaml's trial w (seeds_per_world keeps the first trial of each
# group as it was). The benchmark of docs/performance.md ("6000 runs on 2 cores"). Run:
#   depbench suite scenarios/suites/barn_seeds.yaml -j 2 --no-png --keep none
name: barn_seeds
seed: 20200830
trials: 250
seeds_per_world: 10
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
  - vph
vary:
  sensor_noise: true
  odometry_noise: true
