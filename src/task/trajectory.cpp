#include "coopdyn/task/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "coopdyn/common/error.hpp"

namespace coopdyn {

namespace {

// The quintic blend σ(s) = 10 s³ − 15 s⁴ + 6 s⁵, s = (t − t_k−1) / T, between the waypoints k − 1
// and k around t, with its time derivatives (zero at both waypoints).
struct Blend {
  std::size_t k = 1;
  double value = 0;         ///< σ
  double rate = 0;          ///< dσ/dt (1/s)
  double acceleration = 0;  ///< d²σ/dt² (1/s²)
};

template <typename Waypoints>
Blend blendBetween(const Waypoints& w, double t) {
  Blend b;
  while (b.k + 1 < w.size() && w[b.k].time < t) ++b.k;
  const double T = w[b.k].time - w[b.k - 1].time;
  const double s = std::clamp((t - w[b.k - 1].time) / T, 0.0, 1.0);
  b.value = s * s * s * (10 - 15 * s + 6 * s * s);
  b.rate = 30 * s * s * (1 - s) * (1 - s) / T;
  b.acceleration = 60 * s * (1 - s) * (1 - 2 * s) / (T * T);
  return b;
}

template <typename Waypoints>
void demandIncreasingTimes(const Waypoints& w) {
  COOPDYN_DEMAND(w.size() >= 2, expectedGot("trajectory waypoints (at least)", 2, static_cast<long>(w.size())));
  for (std::size_t k = 0; k < w.size(); ++k) {
    COOPDYN_DEMAND(std::isfinite(w[k].time), "trajectory waypoint times must be finite");
    COOPDYN_DEMAND(k == 0 || w[k].time > w[k - 1].time, "trajectory waypoint times must increase");
  }
}

}  // namespace

ObjectTrajectory::ObjectTrajectory(std::vector<ObjectWaypoint> waypoints) : waypoints_(std::move(waypoints)) {
  demandIncreasingTimes(waypoints_);
}

Transform ObjectTrajectory::poseAt(double t) const { return motionAt(Eigen::Vector3d::Zero(), t).X_WO; }

ObjectMotion ObjectTrajectory::motionAt(const Eigen::Vector3d& com_O, double t) const {
  const Blend b = blendBetween(waypoints_, t);
  const Transform& A = waypoints_[b.k - 1].X_WO;
  const Transform& B = waypoints_[b.k].X_WO;
  const Eigen::Vector3d theta = rotationVector<double>(B.rotation() * A.rotation().transpose());
  const Eigen::Vector3d dp = B.translation() - A.translation();
  ObjectMotion motion;
  motion.X_WO = Transform(rotationFromVector<double>(b.value * theta) * A.rotation(), A.translation() + b.value * dp);
  // R = exp(σ θ̂) R_A about a fixed axis: ω = σ̇ θ, α = σ̈ θ; the point C at r = R c from O.
  const Eigen::Vector3d omega = b.rate * theta, alpha = b.acceleration * theta;
  const Eigen::Vector3d r = motion.X_WO.rotation() * com_O;
  motion.V_WC = Motion(b.rate * dp + omega.cross(r), omega);
  motion.dV_WC << b.acceleration * dp + alpha.cross(r) + omega.cross(omega.cross(r)), alpha;
  return motion;
}

JointTrajectory::JointTrajectory(std::vector<JointWaypoint> waypoints) : waypoints_(std::move(waypoints)) {
  demandIncreasingTimes(waypoints_);
  for (const JointWaypoint& w : waypoints_) {
    COOPDYN_DEMAND(w.q.size() == waypoints_.front().q.size(),
                   expectedGot("joints of every waypoint", waypoints_.front().q.size(), w.q.size()));
    COOPDYN_DEMAND(w.q.allFinite(), "trajectory waypoint joints must be finite");
  }
}

JointMotion JointTrajectory::motionAt(double t) const {
  const Blend b = blendBetween(waypoints_, t);
  const Eigen::VectorXd dq = waypoints_[b.k].q - waypoints_[b.k - 1].q;
  return {waypoints_[b.k - 1].q + b.value * dq, b.rate * dq, b.acceleration * dq};
}

}  // namespace coopdyn
