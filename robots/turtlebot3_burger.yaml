# ROBOTIS TurtleBot3 Burger with its LDS-01 scanner. Sources: ROBOTIS e-manual, TurtleBot3,
# "Features > Specifications" (hardware specifications table: maximum translational and
# rotational velocity, size L x W x H, weight, actuator, LDS); ROBOTIS e-manual, "LDS-01"
# specifications (distance range, scan rate, angular range and resolution, accuracy,
# precision); ROBOTIS e-manual, "XL430-W250" specifications (stall torque, resolution).
# Values not in these come from ROBOTIS's published robot model (turtlebot3_description, a ROS
# package: wheel positions, castor, scanner mount, body outline) and say so; read from our
# memory of that model, they may be off by a millimetre.
robot:
  width: 0.178               # m; e-manual: 138 x 178 x 192 mm (L x W x H), the width over the wheels
  # m; the e-manual's 138 mm length with the body centred 0.032 m behind the wheel axle
  # (turtlebot3_description: base outline 0.140 m long at x = -0.032): 0.069 - 0.032.
  front: 0.037
  rear: 0.101                # m; 0.069 + 0.032; front + rear = 0.138
  axle_track: 0.160          # m; not in the table; turtlebot3_description: wheels at y = +-0.080
  wheel_radius: 0.033        # m; not in the table; turtlebot3_description: 0.033 m wheels
  # turtlebot3_description: the LDS-01 on top, over the body's centre, 0.032 m behind the axle.
  lidar_mount: {x: -0.032, y: 0.0, theta: 0.0}
  drive: traction
  mass: 1.0                  # kg; e-manual: weight (+ SBC + battery + sensors) 1 kg
  # Not published; derived: with the mass centre at the body's centre (x = -0.032) and the one
  # ball castor at x = -0.081, the castor carries 0.032 / 0.081 = 0.4 of the weight.
  drive_load_fraction: 0.6
  # One ball castor (turtlebot3_description: x = -0.081): both castor points on it.
  castor_front_x: -0.081     # m
  castor_rear_x: -0.081      # m
  wheel_friction: 0.8        # not published; rubber tyres on concrete, as the paper's robot
  castor_rolling_resistance: 0.02  # not published; the paper robot's hard castor
  # rad/s; e-manual: maximum translational velocity 0.22 m/s; / 0.033 m = 6.667 rad/s. The
  # table's 2.84 rad/s turn rate is 0.22 m/s over 0.0775 m (a 0.155 m track); with the
  # model's 0.160 m track these wheel limits give 2.75 rad/s, 3 % less.
  wheel_max_speed: 6.666666666666667
  # rad/s^2; not published; chosen: 1.2 m/s^2 at the tyre, the paper robot's default
  # (8 rad/s^2 x 0.15 m), over 0.033 m.
  wheel_max_accel: 36.4
  # N per wheel; XL430-W250 e-manual: stall torque 1.4 N m at 11.1 V; / 0.033 m = 42 N. The
  # tyres slip long before (0.8 x 0.3 x 9.81 N = 2.4 N per wheel).
  wheel_max_force: 42.0
  body_polygon: []           # the 0.138 x 0.178 m rectangle
lidar:
  # LDS-01 e-manual: 360 degrees at 1 degree, 300 +- 10 rpm, 120 to 3,500 mm. The full circle:
  # angle_min and angle_max absent.
  beams: 360                 # 1 degree angular resolution
  rate_hz: 5.0               # Hz; 300 rpm
  range_min: 0.12            # m
  range_max: 3.5             # m
  # Precision +-10 mm below 0.5 m and +-3.5 % from 0.5 to 3.5 m, read as 2 sigma: sigma =
  # 3 mm + 1.75 % of the distance (5 mm at 0.12 m, 12 mm at 0.5 m, 64 mm at 3.5 m).
  noise_a: 0.003
  noise_b: 0.0175
  dropout: 0.0               # not published; the ideal sensor unless asked
  rotating: true             # a spinning head: each beam at its own time
controller:
  # rad/s at the wheel; not published (a cruise speed is the user's choice); chosen 6.0 rad/s
  # = 0.198 m/s, 90 % of the top speed, so gentle steering need not slow the robot.
  v_com: 6.0
odometry:
  ticks_per_rev: 4096        # XL430-W250 e-manual: resolution 4096 pulse/rev
