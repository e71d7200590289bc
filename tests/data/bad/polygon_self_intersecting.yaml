# expect: 8:15: polygon crosses itself
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - type: polygon
      points: [[3, 0], [-2.43, 1.76], [0.93, -2.85], [0.93, 2.85], [-2.43, -1.76]]
