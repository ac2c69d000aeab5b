#include "coopdyn/simulation/general_contact_simulate.hpp"

#include <cmath>
#include <sstream>

#include "coopdyn/common/error.hpp"
#include "integration_support.hpp"
#include "time_loop.hpp"

namespace coopdyn {

namespace {

// The integrated state: joints, centre of mass, orientation increment θ about the step's R_0,
// velocities, surface coordinates and their rates; and its rates, with the powers.
struct StageState {
  Eigen::VectorXd q, v;
  Eigen::Vector3d c, theta, v_c, omega;
  Eigen::VectorXd s, s_dot;
};

struct Derivative {
  Eigen::VectorXd dq, dv;
  Eigen::Vector3d dc, dtheta, dvc, domega;
  Eigen::VectorXd ds, ds_dot;
  double power = 0, friction_power = 0;
};

StageState advance(const StageState& s, const Derivative& d, double h) {
  return {s.q + h * d.dq,    s.v + h * d.dv,         s.c + h * d.dc, s.theta + h * d.dtheta,
          s.v_c + h * d.dvc, s.omega + h * d.domega, s.s + h * d.ds, s.s_dot + h * d.ds_dot};
}

// The general-contact system as the time loop runs it (time_loop.hpp): the torques through the
// actuators, RK4 over its state with the surface coordinates, the unilateral contacts checked at
// every stage, and the watches of its run.
class GeneralContactPlant {
 public:
  using State = GeneralContactState;
  using Sample = GeneralContactSample;

  GeneralContactPlant(const GeneralContactModel& model, const GeneralTorqueLaw& law, const SimulationOptions& options,
                      const GeneralContactState& initial)
      : model_(model), data_(model), law_(law), options_(options),
        actuators_(model.nv(), model.passiveJoints(), detail::effortLimits(model), options.faults),
        sampled_(options.torque_period > 0), applied_(Eigen::VectorXd::Zero(model.nv())),
        commanded_(Eigen::VectorXd::Zero(model.nv())),
        energy_(options.limits.energy_drift, detail::energyScaleFloor(model, initial.task.X_WO)) {}

  // A sampling instant: the law reads the forces the torques held until now produce (a wrist
  // sensor's reading) and its torques are held.
  void sampleTorques(double t, const GeneralContactState& state) {
    updateGeneralContactTerms(model_, data_, state);
    terms_current_ = true;
    solveGeneralContactForwardDynamics(model_, data_, applied_, options_.stabilization);
    evaluateLaw(t, t, state, true);
  }

  // The sample at t under the torques of the step that starts there; its dynamics are the step's
  // first stage.
  GeneralContactSample begin(double t, const GeneralContactState& state, bool steps_on) {
    if (!terms_current_) updateGeneralContactTerms(model_, data_, state);
    terms_current_ = false;
    const Eigen::VectorXd& tau = torquesAt(t, t, state, steps_on);
    solve(t, tau);
    first_stage_ = derivative(startOf(state), tau);
    GeneralContactSample sample;
    sample.time = t;
    sample.state = state;
    sample.tau = tau;
    sample.F = data_.F;
    sample.lambda_RP = data_.lambda_RP;
    sample.lambda_RF = data_.lambda_RF;
    sample.slip = data_.slip;
    sample.energy = generalContactEnergy(model_, data_, state);
    sample.work = work_;
    sample.friction_work = friction_work_;
    sample.contact_error = data_.contact_position_error.cwiseAbs().maxCoeff();
    return sample;
  }

  GeneralContactState step(double t, const GeneralContactState& start, double h, bool from_begin) {
    fault_clock_ = t;
    const Eigen::Matrix3d R0 = start.task.X_WO.rotation();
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
    next.s += combine(&Derivative::ds);
    next.s_dot += combine(&Derivative::ds_dot);
    work_ += combine(&Derivative::power);
    friction_work_ += combine(&Derivative::friction_power);
    return toState(next, R0);
  }

  // The run's limits and extremes at a sample: the joints' range (a leg's stroke among them), the
  // contacts' error and the energy balance.
  void watch(const GeneralContactSample& sample) {
    watchJointRanges(sample);
    max_contact_error_ = std::max(max_contact_error_, sample.contact_error);
    const RunLimits& limits = options_.limits;
    if (limits.closure_position > 0 && sample.contact_error > limits.closure_position) {
      throw NumericalError("the contact error reached " + formatNumber(sample.contact_error) + ", past the limit of " +
                           formatNumber(limits.closure_position) + " (task.limits.closure_error_m): the run has gone bad");
    }
    energy_.check(sample.energy.kinetic, sample.energy.potential, sample.work, sample.friction_work);
  }

  static bool finite(const GeneralContactState& state) {
    return state.q.allFinite() && state.v.allFinite() && state.task.X_WO.translation().allFinite() &&
           state.task.V_WC.toVector().allFinite() && state.task.s_F.allFinite() && state.task.s_F_dot.allFinite();
  }
  double nextFault(double t) const { return actuators_.nextFault(t); }

  void finish(GeneralContactSimulationResult& result) const {
    result.torque_updates = updates_;
    result.saturated_updates = saturated_updates_;
    result.energy_drift_relative = energy_.driftRelative();
    result.max_contact_error = max_contact_error_;
  }

 private:
  StageState startOf(const GeneralContactState& state) const {
    return {state.q,
            state.v,
            state.task.X_WO.transformPoint(model_.object().com_O),
            Eigen::Vector3d::Zero(),
            state.task.V_WC.linear(),
            state.task.V_WC.angular(),
            state.task.s_F,
            state.task.s_F_dot};
  }

  GeneralContactState toState(const StageState& s, const Eigen::Matrix3d& R0) const {
    GeneralContactState state;
    state.q = s.q;
    state.v = s.v;
    const Eigen::Matrix3d R = rotationFromVector<double>(s.theta) * R0;
    state.task.X_WO = Transform(R, s.c - R * model_.object().com_O);
    state.task.V_WC = Motion(s.v_c, s.omega);
    state.task.s_F = s.s;
    state.task.s_F_dot = s.s_dot;
    return state;
  }

  // As CooperativePlant::torquesAt: a continuous law at every stage, a sampled one held, either
  // without the joints failed by `clock`.
  const Eigen::VectorXd& torquesAt(double t, double clock, const GeneralContactState& state, bool count) {
    if (sampled_) {
      actuators_.apply(clock, applied_);
    } else {
      evaluateLaw(t, clock, state, count);
    }
    return applied_;
  }

  void evaluateLaw(double t, double clock, const GeneralContactState& state, bool count) {
    law_(t, state, data_, commanded_);
    applied_ = commanded_;
    const bool clipped = actuators_.apply(clock, applied_);
    if (!count) return;
    ++updates_;
    if (clipped) ++saturated_updates_;
  }

  // Forward dynamics of data's terms under tau; LostContactError when a tool would pull.
  void solve(double t, const Eigen::VectorXd& tau) {
    solveGeneralContactForwardDynamics(model_, data_, tau, options_.stabilization);
    const auto [robot, force] = weakestNormalForce(model_, data_);
    if (robot >= 0 && force < 0) {
      std::ostringstream out;
      out << "at t = " << t << " s: robot '" << model_.robot(robot).name << "' would have to pull on the "
          << model_.object().name << " with " << formatNumber(-force, 3)
          << " N to stay on its surface: the contact is lost (its normal force must stay compressive)";
      throw LostContactError(out.str(), t, robot, force);
    }
  }

  Derivative evaluate(double t, const StageState& s, const Eigen::Matrix3d& R0) {
    const GeneralContactState state = toState(s, R0);
    if (!finite(state)) throw NumericalError("the simulation diverged (non-finite state inside a step)");
    updateGeneralContactTerms(model_, data_, state);
    const Eigen::VectorXd& tau = torquesAt(t, fault_clock_, state, false);
    solve(t, tau);
    return derivative(s, tau);
  }

  Derivative derivative(const StageState& s, const Eigen::VectorXd& tau) const {
    return {s.v,      data_.ddq,     s.v_c,          detail::dexpInverse(s.theta, s.omega), data_.dV_WC.head<3>(),
            data_.dV_WC.tail<3>(), s.s_dot, data_.s_F_ddot, tau.dot(s.v), frictionPower(data_)};
  }

  // Every joint within its position limits: a hexapod's leg within its stroke, an arm's joint
  // within its range. The task cannot be carried out past one.
  void watchJointRanges(const GeneralContactSample& sample) const {
    for (int i = 0; i < model_.numRobots(); ++i) {
      const RobotModel& robot = model_.robot(i).model;
      for (int j = 0; j < robot.nv(); ++j) {
        const double q = sample.state.q[model_.jointOffset(i) + j];
        const auto& joint = robot.joint(j);
        if (q >= joint.position_lower - 1e-9 && q <= joint.position_upper + 1e-9) continue;
        const bool revolute = joint.type == JointType::kRevolute;
        const double unit = revolute ? 180 / M_PI : 1.0;
        const char* name = revolute ? " deg" : " m";
        const int decimals = revolute ? 3 : 5;
        throw NumericalError(model_.jointName(model_.jointOffset(i) + j) + " is at " + formatNumber(q * unit, decimals) + name +
                             ", outside its range [" + formatNumber(joint.position_lower * unit, decimals) + ", " +
                             formatNumber(joint.position_upper * unit, decimals) + "]" + name +
                             ": the task takes the mechanism out of its range");
      }
    }
  }

  const GeneralContactModel& model_;
  GeneralContactData data_;
  const GeneralTorqueLaw& law_;
  const SimulationOptions& options_;
  detail::Actuators actuators_;
  bool sampled_;
  bool terms_current_ = false;  ///< data's terms are of the state begin() is given
  double fault_clock_ = 0;      ///< s: the start of the step being taken
  Eigen::VectorXd applied_, commanded_;  ///< N
  Derivative first_stage_;
  double work_ = 0, friction_work_ = 0;  ///< J
  double max_contact_error_ = 0;
  long updates_ = 0, saturated_updates_ = 0;
  detail::EnergyWatch energy_;
};

}  // namespace

GeneralContactSimulationResult simulateGeneralContacts(const GeneralContactModel& model, const GeneralContactState& initial,
                                                       const GeneralTorqueLaw& torques, const SimulationOptions& options,
                                                       const ProgressCallback& progress,
                                                       const SampleObserver<GeneralContactSample>& observe) {
  GeneralContactPlant plant(model, torques, options, initial);
  GeneralContactSimulationResult result;
  const detail::LoopOutcome outcome = detail::runTimeLoop(plant, initial, options, progress, result.samples,
                                                          [&](const GeneralContactSample& sample, bool recorded) {
                                                            if (observe) observe(sample, recorded);
                                                          });
  plant.finish(result);
  result.completed = outcome.completed;
  result.failure = outcome.failure;
  result.failure_time = outcome.failure_time;
  return result;
}

}  // namespace coopdyn
