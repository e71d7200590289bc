# expect: 6:12: lidar.dropout: must be a number in [0, 1], got 1.5
name: t
planner: direct
goal: {x: 3, y: 1}
lidar:
  dropout: 1.5
