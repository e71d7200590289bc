# expect: 7:3: lidar.beams: duplicate key, first at line 6
name: t
planner: direct
goal: {x: 3, y: 1}
lidar:
  beams: 360
  beams: 180
