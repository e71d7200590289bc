# expect: 7:28: world.obstacles[0].points: a wall needs at least 2 points, got 1
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: wall, points: [[2, 2]]}
