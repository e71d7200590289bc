# expect: 4:7: goal.y: missing (this key is required)
name: t
planner: direct
goal: {x: 3}
