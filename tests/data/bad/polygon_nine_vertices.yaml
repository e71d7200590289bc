# expect: 7:31: world.obstacles[0].points: a polygon needs 3 to 8 vertices (Box2D's limit), got 9
name: t
planner: direct
goal: {x: 3, y: 1}
world:
  obstacles:
    - {type: polygon, points: [[2,2],[3,2],[4,2.5],[4.5,3],[4.5,4],[4,4.5],[3,5],[2,5],[1.5,4]]}
