# expect: 8:32: world.obstacles[0].points[2]: zero-length wall segment
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - type: wall
      points: [[2, 2], [4, 2], [4, 2]]
