# expect: 4:7: goal: (3, 1) lies inside world.obstacles[0]
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  bounds: {min: [-5, -5], max: [10, 10]}
  obstacles:
    - {type: circle, center: [3, 1.1], radius: 0.5}
