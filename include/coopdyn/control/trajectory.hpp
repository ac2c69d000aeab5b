// References a task prescribes and a controller tracks: the object's pose, or one robot's
// joints, through timed waypoints — rest to rest at every waypoint, through the waypoints
// without stopping, or as step set-points.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "coopdyn/spatial/spatial.hpp"

namespace coopdyn {

/// One pose along the object's trajectory.
struct ObjectWaypoint {
  double time = 0;    ///< s
  Transform X_WO;     ///< the object frame O in the world
  bool step = false;  ///< with kRestAtEach: reached by a step at `time` (the previous pose held until then)
};

/// One configuration along a robot's joint trajectory.
struct JointWaypoint {
  double time = 0;    ///< s
  Eigen::VectorXd q;  ///< rad (or m), one entry per joint
};

/// The object's motion at one instant, at its centre of mass C.
struct ObjectMotion {
  Transform X_WO;
  Motion V_WC;                        ///< [v_C; ω], world axes
  Eigen::Matrix<double, 6, 1> dV_WC;  ///< [a_C; α], world axes
};

/// A robot's joint motion at one instant.
struct JointMotion {
  Eigen::VectorXd q, v, a;  ///< rad, rad/s, rad/s² (or m, m/s, m/s²)
};

/// How an object trajectory passes its waypoints.
enum class WaypointBlend {
  /// Rest at every waypoint: between X_A and X_B the origin moves on the straight line and the
  /// orientation turns about the fixed axis of θ = log(R_B R_Aᵀ), both by the quintic
  /// σ(s) = 10 s³ − 15 s⁴ + 6 s⁵ of s = (t − t_A) / (t_B − t_A).
  kRestAtEach,
  /// Through the waypoints without stopping, at rest only at the first and the last: the origin
  /// and the rotation vector φ = log(R R₀ᵀ) from the first waypoint's orientation follow a quintic
  /// Hermite spline, C² (velocity and acceleration continuous), whose velocity and acceleration at
  /// an inner waypoint are those of the parabola through it and its two neighbours (exact on a
  /// path of constant acceleration). Every waypoint must turn less than π from the first.
  kThrough,
  /// Step set-points: each waypoint's pose from its time on, at rest (a regulator's reference).
  kStep
};
const char* waypointBlendName(WaypointBlend blend);

/// The object's pose through waypoints, by `blend`. Before the first waypoint and after the last
/// the object rests there.
class ObjectTrajectory {
 public:
  /// At least two waypoints with increasing times (ContractError otherwise); with kThrough, none
  /// turned by π or more from the first.
  explicit ObjectTrajectory(std::vector<ObjectWaypoint> waypoints, WaypointBlend blend = WaypointBlend::kRestAtEach);

  const std::vector<ObjectWaypoint>& waypoints() const { return waypoints_; }
  WaypointBlend blend() const { return blend_; }
  double endTime() const { return waypoints_.back().time; }
  Transform poseAt(double t) const;
  /// Pose, twist and acceleration at the centre of mass C (com_O: C in O).
  /// Allocation-free.
  ObjectMotion motionAt(const Eigen::Vector3d& com_O, double t) const;

 private:
  // The spline's data at each waypoint: origin p and rotation vector φ (from R₀) with their first
  // and second time derivatives.
  struct Knot {
    Eigen::Vector3d p, dp, ddp, phi, dphi, ddphi;
  };
  ObjectMotion restAtEach(const Eigen::Vector3d& com_O, double t) const;
  ObjectMotion through(const Eigen::Vector3d& com_O, double t) const;
  ObjectMotion step(const Eigen::Vector3d& com_O, double t) const;

  std::vector<ObjectWaypoint> waypoints_;
  WaypointBlend blend_;
  std::vector<Knot> knots_;  ///< with kThrough, one per waypoint
};

/// A robot's joints through waypoints, each joint by the same quintic blend.
class JointTrajectory {
 public:
  /// At least two waypoints with increasing times and equal sizes (ContractError otherwise).
  explicit JointTrajectory(std::vector<JointWaypoint> waypoints);

  const std::vector<JointWaypoint>& waypoints() const { return waypoints_; }
  double endTime() const { return waypoints_.back().time; }
  int size() const { return static_cast<int>(waypoints_.front().q.size()); }
  JointMotion motionAt(double t) const;
  /// The same into motion, allocation-free once its vectors have size().
  void motionAt(double t, JointMotion& motion) const;

 private:
  std::vector<JointWaypoint> waypoints_;
};

}  // namespace coopdyn
