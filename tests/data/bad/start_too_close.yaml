# expect: 8:7: world.obstacles[0]: is 0.003 m from the robot at the start pose
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  bounds: {min: [-5, -5], max: [10, 10]}
  obstacles:
    - {type: box, center: [0.753, 0], size: [0.2, 2]}
