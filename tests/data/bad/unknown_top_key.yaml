# expect: 5:1: lidr: unknown key (did you mean 'lidar'?
name: t
planner: direct
goal: {x: 3, y: 1}
lidr:
  beams: 10
