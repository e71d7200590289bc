# expect: 6:7: controller.kd: must be a number in [0, 100], got -0.5
name: t
planner: direct
goal: {x: 3, y: 1}
controller:
  kd: -0.5
