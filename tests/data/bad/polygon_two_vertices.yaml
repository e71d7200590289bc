# expect: 7:31: got 2
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: polygon, points: [[2, 2], [3, 3]]}
