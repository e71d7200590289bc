# expect: 4:7: goal: (12, 1) lies outside the world
name: t
planner: direct
goal: {x: 12, y: 1}
world:
  bounds: {min: [-2, -2], max: [10, 4]}
