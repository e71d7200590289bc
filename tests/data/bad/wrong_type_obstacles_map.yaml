# expect: 6:14: world.obstacles: must be a list of obstacles
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles: {type: wall}
