#include "coopdyn/simulation/simulate.hpp"

#include <cmath>
#include <sstream>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"
#include "integration_support.hpp"

namespace coopdyn {

namespace {

using detail::Actuators;
using detail::dexpInverse;
using detail::stepsPerTorqueSample;


// The integrated state: joints, centre of mass and orientation (as R_0 and increment θ), the
// velocities, and the work done by the torques.
struct Derivative {
  Eigen::VectorXd dq, dv;
  Eigen::Vector3d dc, dtheta, dvc, domega;
  double power = 0;
};

struct StageState {
  Eigen::VectorXd q, v;
  Eigen::Vector3d c, theta, v_c, omega;
};

// The torques acting on the plant: a continuous law evaluated at every integrator stage, or a
// sampled one evaluated at the sampling instants and held in between.
class TorqueSource {
 public:
  TorqueSource(const CooperativeModel& model, const TorqueLaw& law, const SimulationOptions& options)
      : model_(model), law_(law), actuators_(model.nv(), model.passiveJoints(), detail::effortLimits(model), options.faults),
        sampled_(options.torque_period > 0),
        stabilization_(options.stabilization), commanded_(Eigen::VectorXd::Zero(model.nv())),
        applied_(Eigen::VectorXd::Zero(model.nv())) {}

  bool sampled() const { return sampled_; }
  const Eigen::VectorXd& commanded() const { return commanded_; }
  long updates() const { return updates_; }
  long saturatedUpdates() const { return saturated_updates_; }

  // At an integrator stage: a continuous law at (t, state), from data's terms of state (the
  // step's first stage counts as its update); a sampled law's held torques.
  const Eigen::VectorXd& atStage(double t, const CooperativeState& state, CooperativeData& data, bool first_stage) {
    if (!sampled_) evaluate(t, state, data, first_stage);
    return applied_;
  }

  // A sampling instant: the law reads the plant (data.F under the torques held until now) and its
  // new torques are held.
  void sample(double t, const CooperativeState& state, CooperativeData& data) {
    updateClosedChainTerms(model_, data, state);
    if (!held_) {
      staticHoldingTorques(model_, data, state, applied_);
      actuators_.apply(t, applied_);
      held_ = true;
    }
    solveClosedChainForwardDynamics(model_, data, applied_, stabilization_);
    evaluate(t, state, data, true);
  }

 private:
  void evaluate(double t, const CooperativeState& state, CooperativeData& data, bool count) {
    law_(t, state, data, commanded_);
    applied_ = commanded_;
    const bool clipped = actuators_.apply(t, applied_);
    if (!count) return;
    ++updates_;
    if (clipped) ++saturated_updates_;
  }

  const CooperativeModel& model_;
  const TorqueLaw& law_;
  Actuators actuators_;
  bool sampled_;
  bool held_ = false;  ///< a sampled law's torques have been held once
  ConstraintStabilization stabilization_;
  Eigen::VectorXd commanded_;  ///< N: what the law asked for
  Eigen::VectorXd applied_;    ///< N: what the actuators apply
  long updates_ = 0;
  long saturated_updates_ = 0;
};

class Integrator {
 public:
  Integrator(const CooperativeModel& model, TorqueSource& torques, const SimulationOptions& options)
      : model_(model), data_(model), torques_(torques), options_(options) {}

  CooperativeData& data() { return data_; }

  CooperativeState toState(const StageState& s, const Eigen::Matrix3d& R0) const {
    CooperativeState state;
    state.q = s.q;
    state.v = s.v;
    const Eigen::Matrix3d R = rotationFromVector<double>(s.theta) * R0;
    state.X_WO = Transform(R, s.c - R * model_.object().com_O);
    state.V_WC = Motion(s.v_c, s.omega);
    return state;
  }

  Derivative evaluate(double t, const StageState& s, const Eigen::Matrix3d& R0, bool first_stage = false) {
    const CooperativeState state = toState(s, R0);
    updateClosedChainTerms(model_, data_, state);
    const Eigen::VectorXd& tau = torques_.atStage(t, state, data_, first_stage);
    solveClosedChainForwardDynamics(model_, data_, tau, options_.stabilization);
    Derivative d;
    d.dq = s.v;
    d.dv = data_.ddq;
    d.dc = s.v_c;
    d.dtheta = dexpInverse(s.theta, s.omega);
    d.dvc = data_.dV_WC.head<3>();
    d.domega = data_.dV_WC.tail<3>();
    d.power = tau.dot(s.v);
    return d;
  }

  static StageState advance(const StageState& s, const Derivative& d, double h) {
    return {s.q + h * d.dq, s.v + h * d.dv, s.c + h * d.dc, s.theta + h * d.dtheta, s.v_c + h * d.dvc,
            s.omega + h * d.domega};
  }

  // One RK4 step from s (θ = 0 about R0); returns the new state with θ folded into R.
  CooperativeState step(double t, const CooperativeState& start, double h, double& work) {
    const Eigen::Matrix3d R0 = start.X_WO.rotation();
    const StageState s{start.q, start.v, start.X_WO.transformPoint(model_.object().com_O), Eigen::Vector3d::Zero(),
                       start.V_WC.linear(), start.V_WC.angular()};
    const Derivative k1 = evaluate(t, s, R0, true);
    const Derivative k2 = evaluate(t + h / 2, advance(s, k1, h / 2), R0);
    const Derivative k3 = evaluate(t + h / 2, advance(s, k2, h / 2), R0);
    const Derivative k4 = evaluate(t + h, advance(s, k3, h), R0);
    StageState next = s;
    auto combine = [&](auto member) {
      return (k1.*member + 2 * (k2.*member) + 2 * (k3.*member) + k4.*member) * (h / 6);
    };
    next.q += combine(&Derivative::dq);
    next.v += combine(&Derivative::dv);
    next.c += combine(&Derivative::dc);
    next.theta += combine(&Derivative::dtheta);
    next.v_c += combine(&Derivative::dvc);
    next.omega += combine(&Derivative::domega);
    work += (k1.power + 2 * k2.power + 2 * k3.power + k4.power) * (h / 6);
    return toState(next, R0);
  }

 private:
  const CooperativeModel& model_;
  CooperativeData data_;
  TorqueSource& torques_;
  SimulationOptions options_;
};

// The sample at t: the state, and what the torques of the step that starts there produce.
SimulationSample record(const CooperativeModel& model, CooperativeData& data, double t, const CooperativeState& state,
                        TorqueSource& torques, const SimulationOptions& options, double work) {
  SimulationSample sample;
  sample.time = t;
  sample.state = state;
  updateClosedChainTerms(model, data, state);
  sample.tau = torques.atStage(t, state, data, false);
  sample.tau_commanded = torques.commanded();
  solveClosedChainForwardDynamics(model, data, sample.tau, options.stabilization);
  sample.ddq = data.ddq;
  sample.dV_WC = data.dV_WC;
  sample.F = data.F;
  for (int i = 0; i < model.numRobots(); ++i) sample.contact_wrench.push_back(contactWrench(model, data, data.F, i));
  sample.internal = internalForceReport(model, data, data.F);
  const auto [position, angle] = maxClosureError(model, data);
  sample.closure_position = position;
  sample.closure_angle = angle;
  sample.energy = systemEnergy(model, data, state);
  sample.work = work;
  return sample;
}

// The run's health at each recorded sample: the limits, and each robot's nearest approach to a
// singular configuration. Throws NumericalError naming what and who when a limit is passed.
class RunWatch {
 public:
  RunWatch(const CooperativeModel& model, const RunLimits& limits)
      : model_(model), limits_(limits), nearest_(static_cast<std::size_t>(model.numRobots())), energy_(limits.energy_drift) {}

  const std::vector<NearestSingularity>& nearest() const { return nearest_; }

  void check(const CooperativeData& data, const SimulationSample& sample) {
    for (int i = 0; i < model_.numRobots(); ++i) watchSingularity(data, sample, i);
    if (limits_.closure_position > 0 && sample.closure_position > limits_.closure_position) {
      throw NumericalError("the closure error reached " + formatNumber(sample.closure_position) + " m, past the limit of " +
                           formatNumber(limits_.closure_position) + " m (task.limits.closure_error_m): the run has gone bad");
    }
    if (limits_.closure_angle > 0 && sample.closure_angle > limits_.closure_angle) {
      throw NumericalError("the closure error reached " + formatNumber(sample.closure_angle) + " rad, past the limit of " +
                           formatNumber(limits_.closure_angle) + " rad (task.limits.closure_error_rad): the run has gone bad");
    }
    energy_.check(sample.energy.kinetic, sample.energy.potential, sample.work, 0.0);
  }

 private:
  void watchSingularity(const CooperativeData& data, const SimulationSample& sample, int i) {
    const int n = model_.robot(i).model.nv();
    const double ratio = contactJacobianConditioning(model_, data, i);
    NearestSingularity& nearest = nearest_[static_cast<std::size_t>(i)];
    if (ratio < nearest.ratio || nearest.q.size() == 0) {
      nearest = {ratio, sample.time, sample.state.q.segment(model_.jointOffset(i), n)};
    }
    if (limits_.singularity > 0 && ratio < limits_.singularity) {
      std::string q;
      for (int j = 0; j < n; ++j) {
        const double value = sample.state.q[model_.jointOffset(i) + j];
        const bool revolute = model_.robot(i).model.joint(j).type == JointType::kRevolute;
        q += (j ? ", " : "") + formatNumber(revolute ? value * 180 / M_PI : value, revolute ? 1 : 3);
      }
      throw NumericalError("robot '" + model_.robot(i).name + "' is at a singular configuration (q = [" + q +
                           "] deg or m; σ_min/σ_max of its contact Jacobian " + formatNumber(ratio) + ", below the limit " +
                           formatNumber(limits_.singularity) + ", task.limits.singularity)");
    }
  }

  const CooperativeModel& model_;
  RunLimits limits_;
  std::vector<NearestSingularity> nearest_;
  detail::EnergyWatch energy_;
};

bool finite(const CooperativeState& state) {
  return state.q.allFinite() && state.v.allFinite() && state.X_WO.translation().allFinite() &&
         state.V_WC.toVector().allFinite();
}

}  // namespace

SimulationResult simulate(const CooperativeModel& model, const CooperativeState& initial, const TorqueLaw& torques,
                          const SimulationOptions& options, const ProgressCallback& progress) {
  const long per_sample = stepsPerTorqueSample(options);
  TorqueSource source(model, torques, options);
  Integrator integrator(model, source, options);
  SimulationResult result;
  const long steps = detail::stepCount(options);
  CooperativeState state = initial;
  RunWatch watch(model, options.limits);
  double work = 0;
  double t = 0;
  try {
    for (long n = 0;; ++n) {
      t = static_cast<double>(n) * options.time_step;
      if (n == steps) t = options.duration;
      if (source.sampled() && n % per_sample == 0 && n < steps) source.sample(t, state, integrator.data());
      if (n == 0 || n % options.record_every == 0 || n == steps) {
        result.samples.push_back(record(model, integrator.data(), t, state, source, options, work));
        watch.check(integrator.data(), result.samples.back());
        if (n > 0 && progress && !progress(static_cast<double>(n) / static_cast<double>(steps))) {
          result.completed = false;
          break;
        }
      }
      if (n == steps) break;
      const double h = std::min(options.time_step, options.duration - t);
      state = integrator.step(t, state, h, work);
      if (!finite(state)) {
        t += h;
        throw NumericalError("the simulation diverged (non-finite state)");
      }
    }
  } catch (const NumericalError& error) {
    std::ostringstream out;
    out << "at t = " << t << " s: " << error.what();
    // Kept only when there is more than the initial state to keep.
    if (!options.keep_partial || result.samples.size() < 2) throw NumericalError(out.str());
    result.failure = out.str();
    result.failure_time = t;
  }
  result.nearest_singularity = watch.nearest();
  result.torque_updates = source.updates();
  result.saturated_updates = source.saturatedUpdates();
  return result;
}

double SimulationResult::saturatedFraction() const {
  return torque_updates == 0 ? 0.0 : static_cast<double>(saturated_updates) / static_cast<double>(torque_updates);
}

double SimulationResult::energyDriftRelative() const {
  return detail::energyDriftRelative(samples, [](const SimulationSample&) { return 0.0; });
}

double SimulationResult::maxClosurePosition() const {
  double m = 0;
  for (const auto& s : samples) m = std::max(m, s.closure_position);
  return m;
}
double SimulationResult::maxClosureAngle() const {
  double m = 0;
  for (const auto& s : samples) m = std::max(m, s.closure_angle);
  return m;
}
double SimulationResult::maxInternalForce() const {
  double m = 0;
  for (const auto& s : samples) m = std::max(m, s.internal.max_internal_force);
  return m;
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
