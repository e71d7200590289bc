# expect: 9:7: world.obstacles[1]: overlaps the robot at the start pose
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  bounds: {min: [-5, -5], max: [10, 10]}
  obstacles:
    - {type: wall, points: [[-3, -3], [5, -3]]}
    - {type: circle, center: [0.8, 0.3], radius: 0.2}
