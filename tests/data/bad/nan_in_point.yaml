# expect: 7:31: world.obstacles[0].center[0]: must be a finite number (m), got .NaN (not finite)
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: circle, center: [.NaN, 1], radius: 0.2}
