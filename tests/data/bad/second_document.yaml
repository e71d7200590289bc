# expect: 5:1: a second YAML document
name: t
planner: direct
goal: {x: 3, y: 1}
---
name: u
