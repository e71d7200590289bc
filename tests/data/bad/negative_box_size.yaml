# expect: 7:41: world.obstacles[0].size: must be two finite sizes > 0 m
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: box, center: [2, 2], size: [-1, 1]}
