# expect: 5:1: YAML syntax error
name: t
planner: direct
goal: {x: 3, y: 1
