# expect: 7:30: world.obstacles[0].center: must be a point [x, y] in m, got a list of 3
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: circle, center: [1, 2, 3], radius: 0.2}
