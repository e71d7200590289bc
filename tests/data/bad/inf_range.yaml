# expect: 6:14: lidar.range_max: must be a number > 0 m, got .inf (not finite)
name: t
planner: direct
goal: {x: 3, y: 1}
lidar:
  range_max: .inf
