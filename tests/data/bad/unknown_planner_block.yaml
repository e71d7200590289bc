# expect: 6:3: planners.drect: unknown planner 'drect' (did you mean 'direct'?
name: t
planner: direct
goal: {x: 3, y: 1}
planners:
  drect: {}
