# expect: 2:7: seed: must be an integer in [0, 2^64 - 1], got -1
seed: -1
name: t
planner: direct
goal: {x: 3, y: 1}
