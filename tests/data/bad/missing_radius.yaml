# expect: 7:7: world.obstacles[0].radius: missing (a circle needs it)
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: circle, center: [2, 2]}
