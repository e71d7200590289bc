# expect: 6:3: controller.kpp: unknown key (did you mean 'kp'?
name: t
planner: direct
goal: {x: 3, y: 1}
controller:
  kpp: 1
