# expect: 6:24: physics.velocity_iterations: must be an integer in [1, 1000], got 0
name: t
planner: direct
goal: {x: 3, y: 1}
physics:
  velocity_iterations: 0
