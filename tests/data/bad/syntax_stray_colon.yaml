# expect: 2:8: YAML syntax error
name: t: u
