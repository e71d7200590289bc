# expect: 7:11: planners.direct.gain: unknown parameter 'gain'
name: t
planner: direct
goal: {x: 3, y: 1}
planners:
  direct:
    gain: 1
