# expect: 3:12: YAML syntax error
name: t
goal: [3, 1}
