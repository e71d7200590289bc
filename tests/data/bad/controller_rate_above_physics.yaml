# expect: 6:12: controller.rate_hz: must be at most the physics rate 1/physics.dt = 200 Hz, got 500
name: t
planner: direct
goal: {x: 3, y: 1}
controller:
  rate_hz: 500
