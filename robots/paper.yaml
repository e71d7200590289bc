# The paper's robot ("Dynamic Evasion Point System for Mobile Robots", 2026): an 80 cm square
# differential robot with a rear drive axle, castors and an RPLIDAR-A1-like scanner. Every
# value is today's default (sim/scenario.h), so a scenario with `robot: {file: paper.yaml}`
# runs exactly as one without a robot file (tests/robots). Where the paper gives no value the
# reason for the default is in docs/simulator.md and scenarios/README.md.
robot:
  width: 0.8                 # m; paper Sec. 2.1: 80 cm square body (L in Eq. (17))
  front: 0.65                # m; paper: axle at the rear; not published where: 0.15 m behind it for hubs and castor
  rear: 0.15                 # m; front + rear = the paper's 0.8 m
  axle_track: 0.70           # m; not published; chosen: two wheels inside the 0.8 m body
  wheel_radius: 0.15         # m; not published; chosen so that V_com = 1.5 rad/s is 0.23 m/s (the 53 s run of Sec. 4.2)
  lidar_mount: {x: 0.35, y: 0.0, theta: 0.0}  # m, m, rad; paper Sec. 2.1: 0.35 m ahead of the axle
  drive: traction            # wheel forces with a friction limit (docs/simulator.md)
  mass: 25.0                 # kg; not published; chosen for an 80 cm aluminium frame with a battery
  drive_load_fraction: 0.7   # not published; chosen: the rear axle carries the battery
  castor_front_x: 0.55       # m; not published; chosen near the front edge
  castor_rear_x: -0.10       # m; not published; chosen behind the axle
  wheel_friction: 0.8        # rubber on concrete
  castor_rolling_resistance: 0.02  # hard castors
  wheel_max_speed: 4.0       # rad/s; not published; chosen for geared DC motors (0.6 m/s)
  wheel_max_accel: 8.0       # rad/s^2; not published; chosen for geared DC motors (1.2 m/s^2)
  wheel_max_force: 60.0      # N per wheel; not published; chosen (docs/simulator.md)
  body_polygon: []           # the rectangle [-rear, front] x [-width/2, width/2]
lidar:
  # RPLIDAR-A1-like (paper Sec. 2.1); figures from the A1 data sheet. The full circle:
  # angle_min and angle_max absent.
  beams: 360                 # about 360 samples per turn at 5.5 Hz (2000 samples/s)
  rate_hz: 5.5               # Hz; A1 typical scan rate
  range_min: 0.15            # m; A1 data sheet
  range_max: 12.0            # m; A1 data sheet
  noise_a: 0.002             # m; A1: about 1 % of distance below 3 m, read as 2 mm + 1 %
  noise_b: 0.01
  dropout: 0.0               # the ideal sensor unless asked
  rotating: true             # a spinning head: each beam at its own time
controller:
  v_com: 1.5                 # rad/s at the wheel; paper Sec. 2.3: V_com = 1.5
odometry:
  ticks_per_rev: 1024        # not published; chosen: a common optical encoder
