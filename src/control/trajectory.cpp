#include "coopdyn/control/trajectory.hpp"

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

// The segment [k − 1, k] that holds t: the first k ≥ 1 with t_k ≥ t, the last past the end. By
// bisection: a trajectory of 10⁵ waypoints is evaluated 10⁵ times and more along a check.
template <typename Waypoints>
std::size_t segmentHolding(const Waypoints& w, double t) {
  const auto first_at_or_after = std::lower_bound(w.begin() + 1, w.end() - 1, t, [](const auto& p, double x) { return p.time < x; });
  return static_cast<std::size_t>(first_at_or_after - w.begin());
}

// The last waypoint at or before t (the first before the start).
template <typename Waypoints>
std::size_t lastWaypointBy(const Waypoints& w, double t) {
  const auto first_after = std::upper_bound(w.begin() + 1, w.end(), t, [](double x, const auto& p) { return x < p.time; });
  return static_cast<std::size_t>(first_after - w.begin()) - 1;
}

template <typename Waypoints>
Blend blendBetween(const Waypoints& w, double t) {
  Blend b;
  b.k = segmentHolding(w, t);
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

const char* waypointBlendName(WaypointBlend blend) {
  switch (blend) {
    case WaypointBlend::kRestAtEach:
      return "quintic";
    case WaypointBlend::kThrough:
      return "quintic_spline";
    case WaypointBlend::kStep:
      return "step";
  }
  return "?";
}

namespace {

// The motion of C = O + R c from the origin's motion and the angular velocity and acceleration:
// v_C = ṗ + ω × r, a_C = p̈ + α × r + ω × (ω × r), r = R c.
ObjectMotion motionOfCentre(const Transform& X_WO, const Eigen::Vector3d& dp, const Eigen::Vector3d& ddp,
                            const Eigen::Vector3d& omega, const Eigen::Vector3d& alpha, const Eigen::Vector3d& com_O) {
  ObjectMotion motion;
  motion.X_WO = X_WO;
  const Eigen::Vector3d r = X_WO.rotation() * com_O;
  motion.V_WC = Motion(dp + omega.cross(r), omega);
  motion.dV_WC << ddp + alpha.cross(r) + omega.cross(omega.cross(r)), alpha;
  return motion;
}

// A quintic Hermite segment x(τ), 0 ≤ τ ≤ T, from (x, ẋ, ẍ) at both ends: value and derivatives.
struct QuinticPoint {
  Eigen::Vector3d x, dx, ddx;
};
QuinticPoint quinticHermite(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0, const Eigen::Vector3d& a0,
                            const Eigen::Vector3d& x1, const Eigen::Vector3d& v1, const Eigen::Vector3d& a1, double T,
                            double tau) {
  const Eigen::Vector3d dx = x1 - x0;
  const Eigen::Vector3d c3 = (20 * dx - (8 * v1 + 12 * v0) * T - (3 * a0 - a1) * T * T) / (2 * T * T * T);
  const Eigen::Vector3d c4 = (-30 * dx + (14 * v1 + 16 * v0) * T + (3 * a0 - 2 * a1) * T * T) / (2 * T * T * T * T);
  const Eigen::Vector3d c5 = (12 * dx - 6 * (v1 + v0) * T + (a1 - a0) * T * T) / (2 * T * T * T * T * T);
  QuinticPoint p;
  p.x = x0 + tau * (v0 + tau * (a0 / 2 + tau * (c3 + tau * (c4 + tau * c5))));
  p.dx = v0 + tau * (a0 + tau * (3 * c3 + tau * (4 * c4 + tau * 5 * c5)));
  p.ddx = a0 + tau * (6 * c3 + tau * (12 * c4 + tau * 20 * c5));
  return p;
}

// The SO(3) left Jacobian J(φ) = 1 + a [φ]× + b [φ]×², a = (1 − cos θ)/θ², b = (θ − sin θ)/θ³,
// θ = |φ|: ω = J(φ) φ̇ for R = exp(φ) R₀ (world axes). Also J̇ φ̇ = ã (φ·φ̇) φ × φ̇ +
// b̃ (φ·φ̇) φ × (φ × φ̇) + b φ̇ × (φ × φ̇), with ã = a′(θ)/θ, b̃ = b′(θ)/θ, so α = J φ̈ + J̇ φ̇.
// Series below θ = 1e-3, where the closed forms lose digits.
struct LeftJacobianRates {
  Eigen::Vector3d omega, alpha;
};
LeftJacobianRates angularRates(const Eigen::Vector3d& phi, const Eigen::Vector3d& dphi, const Eigen::Vector3d& ddphi) {
  const double t2 = phi.squaredNorm(), t = std::sqrt(t2);
  double a, b, a_tilde, b_tilde;
  if (t < 1e-3) {
    a = 0.5 - t2 / 24;
    b = 1.0 / 6 - t2 / 120;
    a_tilde = -1.0 / 12 + t2 / 180;
    b_tilde = -1.0 / 60 + t2 / 1260;
  } else {
    const double c = std::cos(t), s = std::sin(t);
    a = (1 - c) / t2;
    b = (t - s) / (t2 * t);
    a_tilde = (t * s - 2 * (1 - c)) / (t2 * t2);
    b_tilde = ((1 - c) * t - 3 * (t - s)) / (t2 * t2 * t);
  }
  auto J = [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(x + a * phi.cross(x) + b * phi.cross(phi.cross(x))); };
  const double rate = phi.dot(dphi);
  const Eigen::Vector3d phi_x_dphi = phi.cross(dphi);
  LeftJacobianRates rates;
  rates.omega = J(dphi);
  rates.alpha = J(ddphi) + a_tilde * rate * phi_x_dphi + b_tilde * rate * phi.cross(phi_x_dphi) + b * dphi.cross(phi_x_dphi);
  return rates;
}

// Of the rotation vectors of the rotation exp(φ) — φ̂ (|φ| + 2π n) for whole n — the one nearest `near`.
Eigen::Vector3d nearestEquivalentRotationVector(const Eigen::Vector3d& phi, const Eigen::Vector3d& near) {
  const double angle = phi.norm();
  if (angle < 1e-12) {
    // The identity: 0, or a whole turn about near's own axis when near is past half a turn.
    const double turns = std::round(near.norm() / (2 * M_PI));
    return turns == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(near.normalized() * (2 * M_PI * turns));
  }
  const Eigen::Vector3d axis = phi / angle;
  Eigen::Vector3d best = phi;
  for (const double shift : {-2 * M_PI, 2 * M_PI}) {
    const Eigen::Vector3d candidate = axis * (angle + shift);
    if ((candidate - near).norm() < (best - near).norm()) best = candidate;
  }
  return best;
}

// Velocity and acceleration at inner waypoint k of the parabola through x_{k−1}, x_k, x_{k+1}.
void parabolaDerivatives(const Eigen::Vector3d& x_prev, const Eigen::Vector3d& x, const Eigen::Vector3d& x_next,
                         double dt_prev, double dt_next, Eigen::Vector3d& dx, Eigen::Vector3d& ddx) {
  const Eigen::Vector3d slope_prev = (x - x_prev) / dt_prev, slope_next = (x_next - x) / dt_next;
  dx = (dt_next * slope_prev + dt_prev * slope_next) / (dt_prev + dt_next);
  ddx = 2 * (slope_next - slope_prev) / (dt_prev + dt_next);
}

}  // namespace

ObjectTrajectory::ObjectTrajectory(std::vector<ObjectWaypoint> waypoints, WaypointBlend blend)
    : waypoints_(std::move(waypoints)), blend_(blend) {
  demandIncreasingTimes(waypoints_);
  for (const ObjectWaypoint& w : waypoints_) {
    COOPDYN_DEMAND(!w.step || blend_ == WaypointBlend::kRestAtEach,
                   "a waypoint reached by a step needs the rest-to-rest (quintic) blend");
  }
  if (blend_ != WaypointBlend::kThrough) return;
  const Eigen::Matrix3d R0t = waypoints_.front().X_WO.rotation().transpose();
  const std::size_t n = waypoints_.size();
  knots_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    Knot& knot = knots_[k];
    knot.p = waypoints_[k].X_WO.translation();
    // The rotation vector from the first waypoint, unwrapped: of the vectors of the same rotation
    // (the axis's angle ± 2π n), the one nearest the previous waypoint's, so that the object turns
    // the shortest way between neighbours, as the rest-to-rest blend does.
    knot.phi = rotationVector<double>(waypoints_[k].X_WO.rotation() * R0t);
    if (k > 0) knot.phi = nearestEquivalentRotationVector(knot.phi, knots_[k - 1].phi);
    if (!(knot.phi.norm() < 2 * M_PI - 1e-3)) {
      throw InputError("waypoints[" + std::to_string(k) + "] turns the object by a full turn or more from the first one (" +
                       formatNumber(knot.phi.norm() * 180 / M_PI, 1) +
                       " deg): a quintic_spline cannot pass it; split the motion, or use quintic");
    }
    knot.dp = knot.ddp = knot.dphi = knot.ddphi = Eigen::Vector3d::Zero();
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double dt_prev = waypoints_[k].time - waypoints_[k - 1].time, dt_next = waypoints_[k + 1].time - waypoints_[k].time;
    parabolaDerivatives(knots_[k - 1].p, knots_[k].p, knots_[k + 1].p, dt_prev, dt_next, knots_[k].dp, knots_[k].ddp);
    parabolaDerivatives(knots_[k - 1].phi, knots_[k].phi, knots_[k + 1].phi, dt_prev, dt_next, knots_[k].dphi,
                        knots_[k].ddphi);
  }
}

Transform ObjectTrajectory::poseAt(double t) const { return motionAt(Eigen::Vector3d::Zero(), t).X_WO; }

ObjectMotion ObjectTrajectory::motionAt(const Eigen::Vector3d& com_O, double t) const {
  switch (blend_) {
    case WaypointBlend::kThrough:
      return through(com_O, t);
    case WaypointBlend::kStep:
      return step(com_O, t);
    case WaypointBlend::kRestAtEach:
      break;
  }
  return restAtEach(com_O, t);
}

ObjectMotion ObjectTrajectory::restAtEach(const Eigen::Vector3d& com_O, double t) const {
  const Blend b = blendBetween(waypoints_, t);
  if (waypoints_[b.k].step) {
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    const Transform& X_WO = t < waypoints_[b.k].time ? waypoints_[b.k - 1].X_WO : waypoints_[b.k].X_WO;
    return motionOfCentre(X_WO, zero, zero, zero, zero, com_O);
  }
  const Transform& A = waypoints_[b.k - 1].X_WO;
  const Transform& B = waypoints_[b.k].X_WO;
  const Eigen::Vector3d theta = rotationVector<double>(B.rotation() * A.rotation().transpose());
  const Eigen::Vector3d dp = B.translation() - A.translation();
  // R = exp(σ θ̂) R_A about a fixed axis: ω = σ̇ θ, α = σ̈ θ.
  const Transform X_WO(rotationFromVector<double>(b.value * theta) * A.rotation(), A.translation() + b.value * dp);
  return motionOfCentre(X_WO, b.rate * dp, b.acceleration * dp, b.rate * theta, b.acceleration * theta, com_O);
}

ObjectMotion ObjectTrajectory::through(const Eigen::Vector3d& com_O, double t) const {
  const std::size_t k = segmentHolding(waypoints_, t);
  const double T = waypoints_[k].time - waypoints_[k - 1].time;
  const double tau = std::clamp(t - waypoints_[k - 1].time, 0.0, T);
  const Knot& a = knots_[k - 1];
  const Knot& b = knots_[k];
  const QuinticPoint p = quinticHermite(a.p, a.dp, a.ddp, b.p, b.dp, b.ddp, T, tau);
  const QuinticPoint phi = quinticHermite(a.phi, a.dphi, a.ddphi, b.phi, b.dphi, b.ddphi, T, tau);
  const LeftJacobianRates rates = angularRates(phi.x, phi.dx, phi.ddx);
  const Transform X_WO(rotationFromVector<double>(phi.x) * waypoints_.front().X_WO.rotation(), p.x);
  return motionOfCentre(X_WO, p.dx, p.ddx, rates.omega, rates.alpha, com_O);
}

ObjectMotion ObjectTrajectory::step(const Eigen::Vector3d& com_O, double t) const {
  const std::size_t k = lastWaypointBy(waypoints_, t);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  return motionOfCentre(waypoints_[k].X_WO, zero, zero, zero, zero, com_O);
}

JointTrajectory::JointTrajectory(std::vector<JointWaypoint> waypoints) : waypoints_(std::move(waypoints)) {
  demandIncreasingTimes(waypoints_);
  for (const JointWaypoint& w : waypoints_) {
    COOPDYN_DEMAND(w.q.size() == waypoints_.front().q.size(),
                   expectedGot("joints of every waypoint", waypoints_.front().q.size(), w.q.size()));
    COOPDYN_DEMAND(w.q.allFinite(), "trajectory waypoint joints must be finite");
  }
}

void JointTrajectory::motionAt(double t, JointMotion& motion) const {
  const Blend b = blendBetween(waypoints_, t);
  const Eigen::VectorXd& from = waypoints_[b.k - 1].q;
  const Eigen::VectorXd& to = waypoints_[b.k].q;
  motion.q = from + b.value * (to - from);
  motion.v = b.rate * (to - from);
  motion.a = b.acceleration * (to - from);
}

JointMotion JointTrajectory::motionAt(double t) const {
  JointMotion motion;
  motionAt(t, motion);
  return motion;
}

}  // namespace coopdyn
