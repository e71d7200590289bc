# expect: 2:1: goal: missing (this key is required)
name: t
planner: direct
