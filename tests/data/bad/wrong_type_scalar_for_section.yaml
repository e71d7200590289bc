# expect: 5:8: lidar: must be a map with keys beams, rate_hz
name: t
planner: direct
goal: {x: 3, y: 1}
lidar: 5
