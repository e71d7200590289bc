# expect: 4:20: goal.x: duplicate key
name: t
planner: direct
goal: {x: 3, y: 1, x: 4}
