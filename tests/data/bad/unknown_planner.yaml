# expect: 3:10: planner: unknown planner 'dirct' (did you mean 'direct'?
name: t
planner: dirct
goal: {x: 3, y: 1}
