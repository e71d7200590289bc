# expect: 6:3: robot.wheel_radious: unknown key (did you mean 'wheel_radius'?
name: t
planner: direct
goal: {x: 3, y: 1}
robot:
  wheel_radious: 0.1
