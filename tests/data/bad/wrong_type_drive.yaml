# expect: 6:10: robot.drive: must be traction or ideal, got hover
name: t
planner: direct
goal: {x: 3, y: 1}
robot:
  drive: hover
