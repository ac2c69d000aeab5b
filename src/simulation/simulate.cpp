#include "coopdyn/simulation/simulate.hpp"

#include <cmath>
#include <sstream>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"

namespace coopdyn {

namespace {

// dexp⁻¹_θ(ω) to third order: ω − ½ θ × ω + (1/12) θ × (θ × ω) (Munthe-Kaas RK4 needs no more).
Eigen::Vector3d dexpInverse(const Eigen::Vector3d& theta, const Eigen::Vector3d& omega) {
  return omega - 0.5 * theta.cross(omega) + theta.cross(theta.cross(omega)) / 12.0;
}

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

// The plant's actuators: the torque law's torques at the actuated joints, none at a passive
// joint, whatever the law asks.
void actuate(double t, const CooperativeState& state, CooperativeData& data, const TorqueLaw& torques,
             const std::vector<int>& passive, Eigen::VectorXd& tau) {
  torques(t, state, data, tau);
  for (const int p : passive) tau[p] = 0;
}

class Integrator {
 public:
  Integrator(const CooperativeModel& model, const TorqueLaw& torques, const SimulationOptions& options)
      : model_(model), data_(model), torques_(torques), options_(options), passive_(model.passiveJoints()),
        tau_(Eigen::VectorXd::Zero(model.nv())) {}

  CooperativeData& data() { return data_; }
  const Eigen::VectorXd& tau() const { return tau_; }

  CooperativeState toState(const StageState& s, const Eigen::Matrix3d& R0) const {
    CooperativeState state;
    state.q = s.q;
    state.v = s.v;
    const Eigen::Matrix3d R = rotationFromVector<double>(s.theta) * R0;
    state.X_WO = Transform(R, s.c - R * model_.object().com_O);
    state.V_WC = Motion(s.v_c, s.omega);
    return state;
  }

  Derivative evaluate(double t, const StageState& s, const Eigen::Matrix3d& R0) {
    const CooperativeState state = toState(s, R0);
    updateClosedChainTerms(model_, data_, state);
    actuate(t, state, data_, torques_, passive_, tau_);
    solveClosedChainForwardDynamics(model_, data_, tau_, options_.stabilization);
    Derivative d;
    d.dq = s.v;
    d.dv = data_.ddq;
    d.dc = s.v_c;
    d.dtheta = dexpInverse(s.theta, s.omega);
    d.dvc = data_.dV_WC.head<3>();
    d.domega = data_.dV_WC.tail<3>();
    d.power = tau_.dot(s.v);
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
    const Derivative k1 = evaluate(t, s, R0);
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
  const TorqueLaw& torques_;
  SimulationOptions options_;
  std::vector<int> passive_;  ///< the model's passive joints (global indices)
  Eigen::VectorXd tau_;
};

SimulationSample record(const CooperativeModel& model, CooperativeData& data, double t, const CooperativeState& state,
                        const TorqueLaw& torques, const SimulationOptions& options, double work) {
  SimulationSample sample;
  sample.time = t;
  sample.state = state;
  sample.tau = Eigen::VectorXd::Zero(model.nv());
  updateClosedChainTerms(model, data, state);
  actuate(t, state, data, torques, model.passiveJoints(), sample.tau);
  solveClosedChainForwardDynamics(model, data, sample.tau, options.stabilization);
  sample.ddq = data.ddq;
  for (int i = 0; i < model.numRobots(); ++i) sample.contact_wrench.push_back(contactWrench(model, data, data.F, i));
  sample.internal = internalForceReport(model, data, data.F);
  const auto [position, angle] = maxClosureError(model, data);
  sample.closure_position = position;
  sample.closure_angle = angle;
  sample.energy = systemEnergy(model, data, state);
  sample.work = work;
  return sample;
}

bool finite(const CooperativeState& state) {
  return state.q.allFinite() && state.v.allFinite() && state.X_WO.translation().allFinite() &&
         state.V_WC.toVector().allFinite();
}

}  // namespace

SimulationResult simulate(const CooperativeModel& model, const CooperativeState& initial, const TorqueLaw& torques,
                          const SimulationOptions& options, const ProgressCallback& progress) {
  if (!(options.time_step > 0) || !(options.duration >= 0) || options.record_every < 1) {
    throw InputError("simulation needs a positive time step, a duration ≥ 0 and record_every ≥ 1");
  }
  Integrator integrator(model, torques, options);
  SimulationResult result;
  const long steps = std::lround(std::ceil(options.duration / options.time_step - 1e-9));
  CooperativeState state = initial;
  double work = 0;
  double t = 0;
  try {
    result.samples.push_back(record(model, integrator.data(), 0.0, state, torques, options, work));
    for (long n = 1; n <= steps; ++n) {
      t = (n - 1) * options.time_step;
      const double h = std::min(options.time_step, options.duration - t);
      state = integrator.step(t, state, h, work);
      t += h;
      if (!finite(state)) throw NumericalError("the simulation diverged (non-finite state)");
      if (n % options.record_every == 0 || n == steps) {
        result.samples.push_back(record(model, integrator.data(), t, state, torques, options, work));
        if (progress && !progress(static_cast<double>(n) / static_cast<double>(steps))) {
          result.completed = false;
          break;
        }
      }
    }
  } catch (const NumericalError& error) {
    std::ostringstream out;
    out << "at t = " << t << " s: " << error.what();
    throw NumericalError(out.str());
  }
  return result;
}

double SimulationResult::energyDriftRelative() const {
  if (samples.empty()) return 0;
  const SimulationSample& first = samples.front();
  double drift = 0, kinetic = 0, potential = 0, work = 0;
  for (const auto& s : samples) {
    drift = std::max(drift, std::abs(s.energy.total() - first.energy.total() - s.work));
    kinetic = std::max(kinetic, s.energy.kinetic);
    potential = std::max(potential, std::abs(s.energy.potential - first.energy.potential));
    work = std::max(work, std::abs(s.work));
  }
  // A run that barely moves has no energy scale of its own: floor it at 1 µJ.
  const double scale = std::max(kinetic + potential + work, 1e-6);
  return drift / scale;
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
