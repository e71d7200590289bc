# expect: 6:11: world.bounds: min must be below max
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  bounds: {min: [5, -2], max: [-5, 4]}
