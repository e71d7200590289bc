# expect: 5:2: YAML syntax error
name: t
goal:
  x: 3
 y: 1
