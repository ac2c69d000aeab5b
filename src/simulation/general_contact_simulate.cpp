#include "coopdyn/simulation/general_contact_simulate.hpp"

#include <cmath>
#include <sstream>

#include "coopdyn/common/error.hpp"
#include "integration_support.hpp"

namespace coopdyn {

namespace {

// The integrated state: joints, centre of mass, orientation increment θ about the step's R_0,
// velocities, surface coordinates and their rates.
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

class Plant {
 public:
  Plant(const GeneralContactModel& model, const GeneralTorqueLaw& law, const SimulationOptions& options)
      : model_(model), data_(model), law_(law), options_(options),
        actuators_(model.nv(), model.passiveJoints(), detail::effortLimits(model), options.faults),
        applied_(Eigen::VectorXd::Zero(model.nv())), commanded_(Eigen::VectorXd::Zero(model.nv())) {}

  GeneralContactData& data() { return data_; }
  const Eigen::VectorXd& applied() const { return applied_; }
  long updates = 0, saturated = 0;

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

  // The law at `state`, its torques clipped and applied. At a sampling instant (read_forces) data
  // also holds the forces the torques held until now produce, as a wrist sensor reads them.
  void updateTorques(double t, const GeneralContactState& state, bool read_forces) {
    updateGeneralContactTerms(model_, data_, state);
    if (read_forces) solveGeneralContactForwardDynamics(model_, data_, applied_, options_.stabilization);
    law_(t, state, data_, commanded_);
    applied_ = commanded_;
    ++updates;
    if (actuators_.apply(t, applied_)) ++saturated;
  }

  // Forward dynamics under the applied torques; LostContactError when a tool would pull.
  void solve(double t, const GeneralContactState& state) {
    updateGeneralContactTerms(model_, data_, state);
    solveGeneralContactForwardDynamics(model_, data_, applied_, options_.stabilization);
    const auto [robot, force] = weakestNormalForce(model_, data_);
    if (robot >= 0 && force < 0) {
      std::ostringstream out;
      out << "at t = " << t << " s: robot '" << model_.robot(robot).name << "' would have to pull on the "
          << model_.object().name << " with " << formatNumber(-force, 3)
          << " N to stay on its surface: the contact is lost (its normal force must stay compressive)";
      throw LostContactError(out.str(), t, robot, force);
    }
  }

  Derivative evaluate(double t, const StageState& s, const Eigen::Matrix3d& R0, bool sampled) {
    const GeneralContactState state = toState(s, R0);
    if (!sampled) updateTorques(t, state, false);
    solve(t, state);
    Derivative d;
    d.dq = s.v;
    d.dv = data_.ddq;
    d.dc = s.v_c;
    d.dtheta = detail::dexpInverse(s.theta, s.omega);
    d.dvc = data_.dV_WC.head<3>();
    d.domega = data_.dV_WC.tail<3>();
    d.ds = s.s_dot;
    d.ds_dot = data_.s_F_ddot;
    d.power = applied_.dot(s.v);
    d.friction_power = frictionPower(data_);
    return d;
  }

  static StageState advance(const StageState& s, const Derivative& d, double h) {
    return {s.q + h * d.dq,         s.v + h * d.dv,         s.c + h * d.dc, s.theta + h * d.dtheta,
            s.v_c + h * d.dvc,      s.omega + h * d.domega, s.s + h * d.ds, s.s_dot + h * d.ds_dot};
  }

  GeneralContactState step(double t, const GeneralContactState& start, double h, bool sampled, double& work,
                           double& friction_work) {
    const Eigen::Matrix3d R0 = start.task.X_WO.rotation();
    const StageState s{start.q,
                       start.v,
                       start.task.X_WO.transformPoint(model_.object().com_O),
                       Eigen::Vector3d::Zero(),
                       start.task.V_WC.linear(),
                       start.task.V_WC.angular(),
                       start.task.s_F,
                       start.task.s_F_dot};
    const Derivative k1 = evaluate(t, s, R0, sampled);
    const Derivative k2 = evaluate(t + h / 2, advance(s, k1, h / 2), R0, sampled);
    const Derivative k3 = evaluate(t + h / 2, advance(s, k2, h / 2), R0, sampled);
    const Derivative k4 = evaluate(t + h, advance(s, k3, h), R0, sampled);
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
    work += combine(&Derivative::power);
    friction_work += combine(&Derivative::friction_power);
    return toState(next, R0);
  }

 private:
  const GeneralContactModel& model_;
  GeneralContactData data_;
  const GeneralTorqueLaw& law_;
  SimulationOptions options_;
  detail::Actuators actuators_;
  Eigen::VectorXd applied_, commanded_;
};

GeneralContactSample record(const GeneralContactModel& model, Plant& plant, double t, const GeneralContactState& state,
                            double work, double friction_work) {
  plant.solve(t, state);
  GeneralContactData& data = plant.data();
  GeneralContactSample sample;
  sample.time = t;
  sample.state = state;
  sample.tau = plant.applied();
  sample.F = data.F;
  sample.lambda_RP = data.lambda_RP;
  sample.lambda_RF = data.lambda_RF;
  sample.slip = data.slip;
  sample.energy = generalContactEnergy(model, data, state);
  sample.work = work;
  sample.friction_work = friction_work;
  sample.contact_error = data.contact_position_error.cwiseAbs().maxCoeff();
  return sample;
}

// The run's limits at each recorded sample: the contact error and the energy balance.
void checkLimits(const RunLimits& limits, const GeneralContactSample& sample, detail::EnergyWatch& energy) {
  if (limits.closure_position > 0 && sample.contact_error > limits.closure_position) {
    throw NumericalError("the contact error reached " + formatNumber(sample.contact_error) + ", past the limit of " +
                         formatNumber(limits.closure_position) + " (task.limits.closure_error_m): the run has gone bad");
  }
  energy.check(sample.energy.kinetic, sample.energy.potential, sample.work, sample.friction_work);
}

bool finite(const GeneralContactState& state) {
  return state.q.allFinite() && state.v.allFinite() && state.task.X_WO.translation().allFinite() &&
         state.task.V_WC.toVector().allFinite() && state.task.s_F.allFinite() && state.task.s_F_dot.allFinite();
}

}  // namespace

GeneralContactSimulationResult simulateGeneralContacts(const GeneralContactModel& model, const GeneralContactState& initial,
                                                       const GeneralTorqueLaw& torques, const SimulationOptions& options,
                                                       const ProgressCallback& progress) {
  const long per_sample = detail::stepsPerTorqueSample(options);
  const bool sampled = options.torque_period > 0;
  Plant plant(model, torques, options);
  GeneralContactSimulationResult result;
  const long steps = detail::stepCount(options);
  GeneralContactState state = initial;
  double work = 0, friction_work = 0, t = 0;
  detail::EnergyWatch energy(options.limits.energy_drift);
  try {
    for (long n = 0;; ++n) {
      t = static_cast<double>(n) * options.time_step;
      if (n == steps) t = options.duration;
      if (n < steps && (sampled ? n % per_sample == 0 : n == 0)) plant.updateTorques(t, state, sampled);
      if (n == 0 || n % options.record_every == 0 || n == steps) {
        result.samples.push_back(record(model, plant, t, state, work, friction_work));
        checkLimits(options.limits, result.samples.back(), energy);
        if (n > 0 && progress && !progress(static_cast<double>(n) / static_cast<double>(steps))) {
          result.completed = false;
          break;
        }
      }
      if (n == steps) break;
      const double h = std::min(options.time_step, options.duration - t);
      state = plant.step(t, state, h, sampled, work, friction_work);
      if (!finite(state)) throw NumericalError("the simulation diverged (non-finite state)");
    }
  } catch (const InputError& error) {
    std::ostringstream out;
    out << "at t = " << t << " s: " << error.message();
    throw InputError(error.location(), out.str());
  } catch (const NumericalError& error) {
    // A lost contact names its own time; the others are given theirs. Kept only when there is
    // more than the initial state to keep.
    const bool lost_contact = dynamic_cast<const LostContactError*>(&error) != nullptr;
    std::ostringstream out;
    if (!lost_contact) out << "at t = " << t << " s: ";
    out << error.what();
    if (!options.keep_partial || result.samples.size() < 2) {
      if (lost_contact) throw;
      throw NumericalError(out.str());
    }
    result.failure = out.str();
    result.failure_time = t;
  }
  result.torque_updates = plant.updates;
  result.saturated_updates = plant.saturated;
  return result;
}

double GeneralContactSimulationResult::energyDriftRelative() const {
  return detail::energyDriftRelative(samples, [](const GeneralContactSample& s) { return s.friction_work; });
}

}  // namespace coopdyn
