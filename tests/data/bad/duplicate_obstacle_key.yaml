# expect: 7:51: world.obstacles[0].radius: duplicate key
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: circle, center: [1, 1], radius: 0.2, radius: 0.3}
