# expect: 6:17: robot.body_polygon: vertices must be counter-clockwise
name: t
planner: direct
goal: {x: 3, y: 1}
robot:
  body_polygon: [[-0.1, 0.3], [0.5, 0.3], [0.5, -0.3], [-0.1, -0.3]]
