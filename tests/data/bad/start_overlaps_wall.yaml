# expect: 8:7: world.obstacles[0]: overlaps the robot at the start pose
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  bounds: {min: [-5, -5], max: [10, 10]}
  obstacles:
    - {type: wall, points: [[-1, 0.3], [1, 0.3]], thickness: 0.1}
