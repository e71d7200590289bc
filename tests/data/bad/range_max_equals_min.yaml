# expect: 7:14: lidar.range_max: must be greater than lidar.range_min (5 m), got 5
name: t
planner: direct
goal: {x: 3, y: 1}
lidar:
  range_min: 5
  range_max: 5
