# expect: 4:7: goal: (3, 7) lies outside the world
name: t
planner: direct
goal: {x: 3, y: 7}
world:
  obstacles:
    - {type: wall, points: [[-2, -2], [6, -2], [6, 4], [-2, 4], [-2, -2]]}
