# expect: 4:3: YAML syntax error
name: t
goal:
	x: 3
