// What both plants of the time loop are made of (simulate.cpp for fixed contacts,
// general_contact_simulate.cpp for general ones): the torques acting on them, their state packed
// as one vector, and one classical RK4 step over it. Internal to the simulation layer.
//
// Packed state x: q (N), v (N), the object's centre of mass c, its orientation increment θ about
// the step's R₀, v_C, ω (3 each), then what a plant adds (a general-contact cell's s_F and ṡ_F),
// then the integrated powers (the joints' work W, and the heat of friction D). The orientation is
// R = exp(S(θ)) R₀ (Munthe-Kaas RK4, docs/simulation.md): θ = 0 at every step's start.
#pragma once

#include <utility>

#include <Eigen/Core>

#include "coopdyn/common/error.hpp"
#include "coopdyn/spatial/rotation.hpp"
#include "coopdyn/spatial/spatial.hpp"
#include "integration_support.hpp"

namespace coopdyn::detail {

/// The torques acting on a plant: a continuous law evaluated at every integrator stage, or a
/// sampled one evaluated at its instants and held in between; either through the actuators.
template <typename State, typename Data, typename Law>
class TorqueSource {
 public:
  TorqueSource(const Law& law, Actuators actuators, bool sampled, int nv)
      : law_(law), actuators_(std::move(actuators)), sampled_(sampled), commanded_(Eigen::VectorXd::Zero(nv)),
        applied_(Eigen::VectorXd::Zero(nv)) {}

  bool sampled() const { return sampled_; }
  const Eigen::VectorXd& commanded() const { return commanded_; }
  /// The torques held now (a sampled law's, or what held the system before its first instant).
  Eigen::VectorXd& held() { return applied_; }
  const Actuators& actuators() const { return actuators_; }
  long updates() const { return updates_; }
  long saturatedUpdates() const { return saturated_updates_; }

  /// The torques at a stage at t: a continuous law's at (t, state), a sampled law's held ones,
  /// either without the joints failed by `clock` (the start of the step). `count`: the stage is
  /// a step's start, and a continuous law's evaluation there is an update.
  const Eigen::VectorXd& at(double t, double clock, const State& state, Data& data, bool count) {
    if (sampled_) {
      actuators_.apply(clock, applied_);
    } else {
      evaluate(t, clock, state, data, count);
    }
    return applied_;
  }

  /// The law at (t, state), its torques through the actuators and held; counted when `count`.
  void evaluate(double t, double clock, const State& state, Data& data, bool count) {
    law_(t, state, data, commanded_);
    applied_ = commanded_;
    const bool clipped = actuators_.apply(clock, applied_);
    if (!count) return;
    ++updates_;
    if (clipped) ++saturated_updates_;
  }

 private:
  const Law& law_;
  Actuators actuators_;
  bool sampled_;
  Eigen::VectorXd commanded_;  ///< N: what the law asked for
  Eigen::VectorXd applied_;    ///< N: what the actuators apply
  long updates_ = 0, saturated_updates_ = 0;
};

/// The joints and the object at the head of a packed state (θ = 0: the step's start).
inline void packJointsAndObject(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Transform& X_WO, const Motion& V_WC,
                                const Eigen::Vector3d& com_O, Eigen::VectorXd& x) {
  const Eigen::Index n = q.size();
  x.head(n) = q;
  x.segment(n, n) = v;
  x.segment<3>(2 * n) = X_WO.transformPoint(com_O);
  x.segment<3>(2 * n + 3).setZero();
  x.segment<3>(2 * n + 6) = V_WC.linear();
  x.segment<3>(2 * n + 9) = V_WC.angular();
}

/// Back from the head of a packed state, the orientation exp(S(θ)) R₀.
inline void unpackJointsAndObject(const Eigen::VectorXd& x, Eigen::Index n, const Eigen::Matrix3d& R0,
                                  const Eigen::Vector3d& com_O, Eigen::VectorXd& q, Eigen::VectorXd& v, Transform& X_WO,
                                  Motion& V_WC) {
  q = x.head(n);
  v = x.segment(n, n);
  const Eigen::Matrix3d R = rotationFromVector<double>(x.segment<3>(2 * n + 3)) * R0;
  X_WO = Transform(R, x.segment<3>(2 * n) - R * com_O);
  V_WC = Motion(x.segment<3>(2 * n + 6), x.segment<3>(2 * n + 9));
}

/// The rates of the head of a packed state: q̇ = v, v̇ = q̈, ċ = v_C, θ̇ = dexp⁻¹_θ(ω), [a_C; α].
inline void jointAndObjectRates(const Eigen::VectorXd& x, Eigen::Index n, const Eigen::VectorXd& ddq,
                                const Eigen::Matrix<double, 6, 1>& dV_WC, Eigen::VectorXd& rates) {
  rates.head(n) = x.segment(n, n);
  rates.segment(n, n) = ddq;
  rates.segment<3>(2 * n) = x.segment<3>(2 * n + 6);
  rates.segment<3>(2 * n + 3) = dexpInverse(x.segment<3>(2 * n + 3), x.segment<3>(2 * n + 9));
  rates.segment<6>(2 * n + 6) = dV_WC;
}

/// One classical RK4 step of h from x at t, its first stage's rates k1 given:
/// x + h/6 (k1 + 2 k2 + 2 k3 + k4), the others from rates(t, x). NumericalError when a stage's
/// state is not finite (the plant's dynamics are never asked for one).
template <typename Rates>
Eigen::VectorXd rungeKutta4(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& k1, double h, Rates&& rates) {
  const auto stage = [&](double stage_t, const Eigen::VectorXd& stage_x) {
    if (!stage_x.allFinite()) throw NumericalError("the simulation diverged (non-finite state inside a step)");
    return rates(stage_t, stage_x);
  };
  const Eigen::VectorXd k2 = stage(t + h / 2, x + (h / 2) * k1);
  const Eigen::VectorXd k3 = stage(t + h / 2, x + (h / 2) * k2);
  const Eigen::VectorXd k4 = stage(t + h, x + h * k3);
  return x + (k1 + 2 * k2 + 2 * k3 + k4) * (h / 6);
}

}  // namespace coopdyn::detail
