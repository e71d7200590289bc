# expect: 6:11: world.bounds.max: missing
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  bounds: {min: [5, -2]}
