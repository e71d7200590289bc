# expect: 6:22: limits.stop_on_collision: must be true or false, got yes
name: t
planner: direct
goal: {x: 3, y: 1}
limits:
  stop_on_collision: yes
