# expect: 6:10: lidar.beams: must be an integer in [1, 10000], got 99999999999999999999999
name: t
planner: direct
goal: {x: 3, y: 1}
lidar:
  beams: 99999999999999999999999
