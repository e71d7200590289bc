# expect: 7:48: world.obstacles[0].points[2]: vertex is 0.001 m from vertex 1
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: polygon, points: [[2, 2], [3, 2], [3, 2.001], [2.5, 3]]}
