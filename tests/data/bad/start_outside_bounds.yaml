# expect: 5:8: start: (-5, 0) lies outside the world
name: t
planner: direct
goal: {x: 3, y: 1}
start: {x: -5, y: 0}
world:
  bounds: {min: [-2, -2], max: [10, 4]}
