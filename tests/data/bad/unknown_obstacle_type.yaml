# expect: 7:14: world.obstacles[0].type: unknown obstacle type cirle (did you mean 'circle'?
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: cirle, center: [1, 1], radius: 0.2}
