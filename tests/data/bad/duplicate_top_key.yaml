# expect: 5:1: name: duplicate key, first at line 2
name: t
planner: direct
goal: {x: 3, y: 1}
name: u
