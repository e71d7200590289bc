# expect: 7:31: world.obstacles[0].points: degenerate polygon
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: polygon, points: [[2, 2], [3, 3], [4, 4]]}
