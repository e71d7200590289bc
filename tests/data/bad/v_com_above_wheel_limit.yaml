# expect: 6:10: controller.v_com: must be at most robot.wheel_max_speed (4 rad/s), got 5
name: t
planner: direct
goal: {x: 3, y: 1}
controller:
  v_com: 5
