# expect: 7:38: world.obstacles[0].radios: unknown key (did you mean 'radius'?
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: circle, center: [1, 1], radios: 0.2}
