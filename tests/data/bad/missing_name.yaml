# expect: 2:1: name: missing (this key is required)
planner: direct
goal: {x: 3, y: 1}
