#include "coopdyn/simulation/simulate.hpp"

#include <cmath>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "integration_support.hpp"
#include "time_loop.hpp"

namespace coopdyn {

namespace {

using detail::dexpInverse;

// The integrated state: joints, centre of mass and orientation (as R_0 and increment θ), the
// velocities; and its rates, with the power of the torques.
struct StageState {
  Eigen::VectorXd q, v;
  Eigen::Vector3d c, theta, v_c, omega;
};

struct Derivative {
  Eigen::VectorXd dq, dv;
  Eigen::Vector3d dc, dtheta, dvc, domega;
  double power = 0;
};

StageState advance(const StageState& s, const Derivative& d, double h) {
  return {s.q + h * d.dq, s.v + h * d.dv, s.c + h * d.dc, s.theta + h * d.dtheta, s.v_c + h * d.dvc, s.omega + h * d.domega};
}

// The closed chain as the time loop runs it (time_loop.hpp): the torques acting on it (a
// continuous law evaluated at every stage, or a sampled one held between its instants, both
// through the actuators), RK4 over its state, and the watches of its run.
class CooperativePlant {
 public:
  using State = CooperativeState;
  using Sample = SimulationSample;

  CooperativePlant(const CooperativeModel& model, const TorqueLaw& law, const SimulationOptions& options,
                   const CooperativeState& initial)
      : model_(model), data_(model), law_(law), options_(options),
        actuators_(model.nv(), model.passiveJoints(), detail::effortLimits(model), options.faults),
        sampled_(options.torque_period > 0), commanded_(Eigen::VectorXd::Zero(model.nv())),
        applied_(Eigen::VectorXd::Zero(model.nv())),
        energy_(options.limits.energy_drift, detail::energyScaleFloor(model, initial.X_WO)) {
    result_.nearest_singularity.resize(static_cast<std::size_t>(model.numRobots()));
    if (options.limits.friction_cone == RunLimits::FrictionCone::kOff) return;
    for (int i = 0; i < model.numRobots(); ++i) {
      const Grasp& grasp = model.grasp(i);
      if (grasp.contact != ContactType::kRigid && grasp.friction > 0) result_.friction_cones.push_back({i, grasp.friction});
    }
  }

  // A sampling instant: the law reads the plant (data.F under the torques held until now; at the
  // first, the static holding torques') and its new torques are held.
  void sampleTorques(double t, const CooperativeState& state) {
    updateClosedChainTerms(model_, data_, state);
    terms_current_ = true;
    if (!held_) {
      staticHoldingTorques(model_, data_, state, applied_);
      actuators_.apply(t, applied_);
      held_ = true;
    }
    solveClosedChainForwardDynamics(model_, data_, applied_, options_.stabilization);
    evaluateLaw(t, t, state, true);
  }

  // The sample at t under the torques of the step that starts there; its dynamics are the step's
  // first stage.
  SimulationSample begin(double t, const CooperativeState& state, bool steps_on) {
    if (!terms_current_) updateClosedChainTerms(model_, data_, state);
    terms_current_ = false;
    const Eigen::VectorXd& tau = torquesAt(t, t, state, steps_on);
    solveClosedChainForwardDynamics(model_, data_, tau, options_.stabilization);
    first_stage_ = derivative(startOf(state), tau);
    SimulationSample sample;
    sample.time = t;
    sample.state = state;
    sample.tau = tau;
    sample.tau_commanded = commanded_;
    sample.ddq = data_.ddq;
    sample.dV_WC = data_.dV_WC;
    sample.F = data_.F;
    for (int i = 0; i < model_.numRobots(); ++i) sample.contact_wrench.push_back(contactWrench(model_, data_, data_.F, i));
    sample.internal = internalForceReport(model_, data_, data_.F);
    const auto [position, angle] = maxClosureError(model_, data_);
    sample.closure_position = position;
    sample.closure_angle = angle;
    sample.energy = systemEnergy(model_, data_, state);
    sample.work = work_;
    return sample;
  }

  // One RK4 step of h from `start` (θ = 0 about its R_0), θ folded into R at the end.
  CooperativeState step(double t, const CooperativeState& start, double h, bool from_begin) {
    fault_clock_ = t;
    const Eigen::Matrix3d R0 = start.X_WO.rotation();
    const StageState s = startOf(start);
    const Derivative k1 = from_begin ? first_stage_ : evaluate(t, s, R0);
    const Derivative k2 = evaluate(t + h / 2, advance(s, k1, h / 2), R0);
    const Derivative k3 = evaluate(t + h / 2, advance(s, k2, h / 2), R0);
    const Derivative k4 = evaluate(t + h, advance(s, k3, h), R0);
    auto combine = [&](auto member) { return (k1.*member + 2 * (k2.*member) + 2 * (k3.*member) + k4.*member) * (h / 6); };
    StageState next = s;
    next.q += combine(&Derivative::dq);
    next.v += combine(&Derivative::dv);
    next.c += combine(&Derivative::dc);
    next.theta += combine(&Derivative::dtheta);
    next.v_c += combine(&Derivative::dvc);
    next.omega += combine(&Derivative::domega);
    work_ += combine(&Derivative::power);
    return toState(next, R0);
  }

  // The run's limits and extremes at a sample, from data's terms of its state (right after begin).
  void watch(const SimulationSample& sample) {
    for (int i = 0; i < model_.numRobots(); ++i) watchSingularity(sample, i);
    for (FrictionConeRecord& cone : result_.friction_cones) watchFrictionCone(sample, cone);
    result_.max_closure_position = std::max(result_.max_closure_position, sample.closure_position);
    result_.max_closure_angle = std::max(result_.max_closure_angle, sample.closure_angle);
    result_.max_internal_force = std::max(result_.max_internal_force, sample.internal.max_internal_force);
    const RunLimits& limits = options_.limits;
    if (limits.closure_position > 0 && sample.closure_position > limits.closure_position) {
      throw NumericalError("the closure error reached " + formatNumber(sample.closure_position) + " m, past the limit of " +
                           formatNumber(limits.closure_position) + " m (task.limits.closure_error_m): the run has gone bad");
    }
    if (limits.closure_angle > 0 && sample.closure_angle > limits.closure_angle) {
      throw NumericalError("the closure error reached " + formatNumber(sample.closure_angle) + " rad, past the limit of " +
                           formatNumber(limits.closure_angle) + " rad (task.limits.closure_error_rad): the run has gone bad");
    }
    energy_.check(sample.energy.kinetic, sample.energy.potential, sample.work, 0.0);
  }

  static bool finite(const CooperativeState& state) {
    return state.q.allFinite() && state.v.allFinite() && state.X_WO.translation().allFinite() &&
           state.V_WC.toVector().allFinite();
  }
  double nextFault(double t) const { return actuators_.nextFault(t); }

  // What the run found beside its samples.
  SimulationResult& result() {
    result_.energy_drift_relative = energy_.driftRelative();
    result_.torque_updates = updates_;
    result_.saturated_updates = saturated_updates_;
    return result_;
  }

 private:
  StageState startOf(const CooperativeState& state) const {
    return {state.q, state.v, state.X_WO.transformPoint(model_.object().com_O), Eigen::Vector3d::Zero(), state.V_WC.linear(),
            state.V_WC.angular()};
  }

  CooperativeState toState(const StageState& s, const Eigen::Matrix3d& R0) const {
    CooperativeState state;
    state.q = s.q;
    state.v = s.v;
    const Eigen::Matrix3d R = rotationFromVector<double>(s.theta) * R0;
    state.X_WO = Transform(R, s.c - R * model_.object().com_O);
    state.V_WC = Motion(s.v_c, s.omega);
    return state;
  }

  // The torques at a stage at t: a continuous law's at (t, state), a sampled law's held ones,
  // either without the joints failed by `clock` (the start of the step).
  const Eigen::VectorXd& torquesAt(double t, double clock, const CooperativeState& state, bool count) {
    if (sampled_) {
      actuators_.apply(clock, applied_);
    } else {
      evaluateLaw(t, clock, state, count);
    }
    return applied_;
  }

  void evaluateLaw(double t, double clock, const CooperativeState& state, bool count) {
    law_(t, state, data_, commanded_);
    applied_ = commanded_;
    const bool clipped = actuators_.apply(clock, applied_);
    if (!count) return;
    ++updates_;
    if (clipped) ++saturated_updates_;
  }

  Derivative evaluate(double t, const StageState& s, const Eigen::Matrix3d& R0) {
    const CooperativeState state = toState(s, R0);
    if (!finite(state)) throw NumericalError("the simulation diverged (non-finite state inside a step)");
    updateClosedChainTerms(model_, data_, state);
    const Eigen::VectorXd& tau = torquesAt(t, fault_clock_, state, false);
    solveClosedChainForwardDynamics(model_, data_, tau, options_.stabilization);
    return derivative(s, tau);
  }

  // The rates at s from data's forward dynamics under tau.
  Derivative derivative(const StageState& s, const Eigen::VectorXd& tau) const {
    return {s.v, data_.ddq, s.v_c, dexpInverse(s.theta, s.omega), data_.dV_WC.head<3>(), data_.dV_WC.tail<3>(), tau.dot(s.v)};
  }

  void watchSingularity(const SimulationSample& sample, int i) {
    const int n = model_.robot(i).model.nv();
    const double ratio = contactJacobianConditioning(model_, data_, i);
    NearestSingularity& nearest = result_.nearest_singularity[static_cast<std::size_t>(i)];
    if (ratio < nearest.ratio || nearest.q.size() == 0) {
      nearest = {ratio, sample.time, sample.state.q.segment(model_.jointOffset(i), n)};
    }
    if (options_.limits.singularity > 0 && ratio < options_.limits.singularity) {
      std::string q;
      for (int j = 0; j < n; ++j) {
        const double value = sample.state.q[model_.jointOffset(i) + j];
        const bool revolute = model_.robot(i).model.joint(j).type == JointType::kRevolute;
        q += (j ? ", " : "") + formatNumber(revolute ? value * 180 / M_PI : value, revolute ? 1 : 3);
      }
      throw NumericalError("robot '" + model_.robot(i).name + "' is at a singular configuration (q = [" + q +
                           "] deg or m; σ_min/σ_max of its contact Jacobian " + formatNumber(ratio) + ", below the limit " +
                           formatNumber(options_.limits.singularity) + ", task.limits.singularity)");
    }
  }

  // |f_t| ≤ μ f_n, f_n > 0 at a non-rigid contact; a failure past it when the limits say so.
  void watchFrictionCone(const SimulationSample& sample, FrictionConeRecord& cone) {
    const int i = cone.robot;
    const ContactForceSplit f =
        splitContactForce(model_.planar(), sample.F.segment(model_.contactOffset(i), model_.contactDimension(i)));
    const bool pulls = !(f.normal > 0);
    const double ratio = pulls ? 0.0 : f.tangential / (cone.friction * f.normal);
    if (ratio > cone.max_ratio) {
      cone.max_ratio = ratio;
      cone.max_ratio_time = sample.time;
    }
    if (pulls && cone.first_pull < 0) cone.first_pull = sample.time;
    if (ratio > 1 + 1e-9 && cone.first_past < 0) cone.first_past = sample.time;
    if (options_.limits.friction_cone != RunLimits::FrictionCone::kFail || !(pulls || ratio > 1 + 1e-9)) return;
    const std::string& name = model_.robot(i).name;
    if (pulls) {
      throw NumericalError("robot '" + name + "' would have to pull on the object (normal force " + formatNumber(f.normal, 3) +
                           " N): a point contact only pushes (task.limits.friction_cone)");
    }
    throw NumericalError("the contact force of robot '" + name + "' left its friction cone: " + formatNumber(f.tangential, 3) +
                         " N across the normal against μ f_n = " + formatNumber(cone.friction * f.normal, 3) + " N, " +
                         formatNumber(ratio, 3) + " times what μ = " + formatNumber(cone.friction) +
                         " allows (task.limits.friction_cone)");
  }

  const CooperativeModel& model_;
  CooperativeData data_;
  const TorqueLaw& law_;
  const SimulationOptions& options_;
  detail::Actuators actuators_;
  bool sampled_;
  bool held_ = false;           ///< a sampled law's torques have been held once
  bool terms_current_ = false;  ///< data's terms are of the state begin() is given (a sampling instant made them)
  double fault_clock_ = 0;      ///< s: the start of the step being taken, for the actuators' faults
  Eigen::VectorXd commanded_;   ///< N: what the law asked for
  Eigen::VectorXd applied_;     ///< N: what the actuators apply
  Derivative first_stage_;      ///< begin()'s rates: the next step's first stage
  double work_ = 0;             ///< J: ∫ τ · q̇ dt so far
  long updates_ = 0, saturated_updates_ = 0;
  detail::EnergyWatch energy_;
  SimulationResult result_;
};

}  // namespace

SimulationResult simulate(const CooperativeModel& model, const CooperativeState& initial, const TorqueLaw& torques,
                          const SimulationOptions& options, const ProgressCallback& progress,
                          const SampleObserver<SimulationSample>& observe) {
  CooperativePlant plant(model, torques, options, initial);
  std::vector<SimulationSample> samples;
  const detail::LoopOutcome outcome = detail::runTimeLoop(plant, initial, options, progress, samples,
                                                          [&](const SimulationSample& sample, bool recorded) {
                                                            if (observe) observe(sample, recorded);
                                                          });
  SimulationResult result = std::move(plant.result());
  result.samples = std::move(samples);
  result.completed = outcome.completed;
  result.failure = outcome.failure;
  result.failure_time = outcome.failure_time;
  return result;
}

double SimulationResult::saturatedFraction() const {
  return torque_updates == 0 ? 0.0 : static_cast<double>(saturated_updates) / static_cast<double>(torque_updates);
}

void staticHoldingTorques(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                          Eigen::VectorXd& tau, const Eigen::VectorXd& squeeze) {
  // F = F_s + W⁺ (Y − W F_s) with the static load Y = h_o (object rows): the minimum-norm
  // wrenches that carry the object plus the internal part of the squeeze F_s.
  const bool squeezing = squeeze.size() == model.numContactComponents();
  CooperativeModel::ObjectVector residual = model.objectComponents(data.h_o);
  if (squeezing) residual.noalias() -= data.W.lazyProduct(squeeze);
  const CooperativeModel::ObjectMatrix WWt = data.W.lazyProduct(data.W.transpose());
  const CooperativeModel::ObjectVector z = Eigen::LLT<CooperativeModel::ObjectMatrix>(WWt).solve(residual);
  data.holding_contact_force.noalias() = data.W.transpose().lazyProduct(z);
  if (squeezing) data.holding_contact_force += squeeze;
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& robot = model.robot(i);
    const int n = robot.model.nv(), offset = model.jointOffset(i);
    tau.segment(offset, n) =
        gravityTorques(robot.model, data.robot[static_cast<std::size_t>(i)], state.q.segment(offset, n));
  }
  tau.noalias() += data.A.transpose().lazyProduct(data.holding_contact_force);
}

}  // namespace coopdyn
