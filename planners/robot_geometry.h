// What a planner may know of the robot's body and sensor placement.
#pragma once

#include <cmath>

#include "planners/geometry.h"

namespace depbench::planners {

/// Robot frame: origin at the centre of the drive axle, x forward, y left (REP-103).
struct RobotGeometry {
  /// Body width in metres: L in Eq. (17), C_min = L + 2 eps. Paper: 0.8 (square robot).
  double width = 0.8;
  /// Distance from the axle to the front edge of the body, metres. The paper puts the axle
  /// at the rear of an 0.8 m body but gives no offset; 0.65 leaves 0.15 m behind the axle
  /// for the wheels' hubs and the rear castor (our choice).
  double front = 0.65;
  /// Distance from the axle to the rear edge of the body, metres (front + rear = 0.8).
  double rear = 0.15;
  /// Distance between the drive wheels' contact points, metres (L in Eq. (2)). Not in the
  /// paper; 0.70 fits two wheels inside an 0.8 m body.
  double axle_track = 0.70;
  /// Drive wheel radius, metres (r in Eq. (2)). Not in the paper; chosen so that the paper's
  /// V_com = 1.5 rad/s gives about 0.23 m/s, the speed the 53 s run of Sec. 4.2 implies.
  double wheel_radius = 0.15;
  /// LiDAR pose in the robot frame. Paper Sec. 2.1: 0.35 m ahead of the axle centre, yaw 0.
  Pose2 lidar_mount{0.35, 0.0, 0.0};

  /// Half the body width, metres.
  double half_width() const { return 0.5 * width; }
  /// How far the body's centre is ahead of the axle, metres: (front - rear) / 2.
  double centre_x() const { return 0.5 * (front - rear); }
  /// Radius of the disc about the body's centre that holds the body, metres.
  double disc_radius() const { return std::hypot(0.5 * (front + rear), half_width()); }
};

}  // namespace depbench::planners
