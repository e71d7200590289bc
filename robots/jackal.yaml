# Clearpath Robotics Jackal UGV with a SICK LMS111 scanner on its front mounting plate.
# Sources: "Jackal Unmanned Ground Vehicle" data sheet (Clearpath Robotics; "Technical
# specifications" table: dimensions, weight, maximum speed); SICK "LMS111-10100" product data
# sheet (field of view, angular resolution, scanning frequency, operating range, errors).
# Values not in the data sheets come from Clearpath's published robot model
# (jackal_description / jackal_control, ROS packages) and say so; those we read from memory of
# that model are marked "about" and may be off by a few millimetres.
#
# What the simulator does not model: the Jackal is a four-wheel skid-steer robot. It runs here
# as a differential drive whose two wheels sit at the middle of the body (its turning
# centre), with all the weight on them; the lateral scrub of skid steering, which makes the
# real robot turn harder (Clearpath's controller multiplies the track by 1.5 for it), is left
# out, so turning on the spot is easier here than on the robot.
robot:
  width: 0.43                # m; data sheet: 508 x 430 x 250 mm (L x W x H)
  front: 0.254               # m; half the data sheet's 508 mm length: skid steering turns about the middle
  rear: 0.254                # m; as front
  axle_track: 0.376          # m; not in the data sheet; jackal_control's wheel_separation, about 0.3756 m
  wheel_radius: 0.098        # m; not in the data sheet; jackal_description's wheel radius, about 0.098 m
  # Not in the data sheet; jackal_description's front accessory mount, about 0.12 m ahead of
  # the centre (the LMS111 sits on it, looking forward).
  lidar_mount: {x: 0.12, y: 0.0, theta: 0.0}
  drive: traction
  mass: 17.0                 # kg; data sheet: 17 kg
  drive_load_fraction: 1.0   # all four wheels drive and carry the weight; there are no castors
  # No castors: the model's two castor points carry no load (drive_load_fraction 1), so they
  # do nothing; placed at the front and rear wheel axles (jackal_description: about 0.131 m
  # from the centre, a 0.262 m wheelbase).
  castor_front_x: 0.131      # m
  castor_rear_x: -0.131      # m
  wheel_friction: 0.8        # not published; rubber tyres on concrete, as the paper's robot
  castor_rolling_resistance: 0.02  # no load on the castor points (above), so no effect
  wheel_max_speed: 20.4      # rad/s; data sheet: maximum speed 2.0 m/s; / 0.098 m = 20.4 rad/s
  # rad/s^2; not published; chosen: 1.2 m/s^2 at the tyre, the paper robot's default
  # (8 rad/s^2 x 0.15 m), over 0.098 m.
  wheel_max_accel: 12.2
  # N per side; not published; chosen: the paper robot's 60 N. Two sides accelerate 17 kg at
  # 7 m/s^2, far above the acceleration limit, so the limit, not the force, governs.
  wheel_max_force: 60.0
  body_polygon: []           # the 0.508 x 0.43 m rectangle
lidar:
  # SICK LMS111-10100 data sheet: 270 degree field of view, 0.25 or 0.5 degree angular
  # resolution, 25 or 50 Hz scanning frequency. Chosen: 0.5 degree at 25 Hz, the cheapest
  # setting to simulate; for 0.25 degree set beams: 1081.
  beams: 541                 # 270 / 0.5 + 1: the first and last beam on the limits
  angle_min: -2.356194490192345  # rad; -135 degrees
  angle_max: 2.356194490192345   # rad; +135 degrees
  rate_hz: 25.0              # Hz; data sheet: 25 / 50 Hz
  # m; data sheet operating range 0.5 m to 20 m. Closer than 0.5 m the scanner reports
  # nothing: about 0.37 m ahead of the bumper the robot is blind.
  range_min: 0.5
  range_max: 20.0            # m; data sheet: 20 m (18 m at 10 % remission)
  noise_a: 0.012             # m; data sheet: statistical error 12 mm (1 sigma); systematic +-30 mm is left out
  noise_b: 0.0
  dropout: 0.0               # not published; the ideal sensor unless asked
  rotating: true             # a rotating mirror: each beam at its own time
controller:
  # rad/s at the wheel; not published (a cruise speed is the user's choice); chosen 0.5 m/s,
  # a quarter of the top speed and a usual indoor navigation speed: 0.5 / 0.098 = 5.1 rad/s.
  v_com: 5.1
odometry:
  ticks_per_rev: 1024        # not published in the data sheet; chosen as the paper robot's
