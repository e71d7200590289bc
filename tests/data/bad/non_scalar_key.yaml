# expect: 5:3: scenario: keys must be plain names, got a list
name: t
planner: direct
goal: {x: 3, y: 1}
? [a, b]
: 1
