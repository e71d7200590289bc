# expect: 6:14: lidar.range_max: must be greater than lidar.range_min (0.15 m), got 0.1
name: t
planner: direct
goal: {x: 3, y: 1}
lidar:
  range_max: 0.1
