#include "coopdyn/cooperative/closed_chain_motion.hpp"

#include <Eigen/LU>
#include <Eigen/QR>

#include "coopdyn/common/error.hpp"
#include "coopdyn/cooperative/closed_chain_kinematics.hpp"

namespace coopdyn {

ClosedChainMotion::ClosedChainMotion(const CooperativeModel& model)
    : state{Eigen::VectorXd::Zero(model.nv()), Eigen::VectorXd::Zero(model.nv()), Transform::Identity(), Motion::Zero()},
      ddq(Eigen::VectorXd::Zero(model.nv())) {}

namespace {

// Least-norm x with A_i x = rhs for robot i; throws when A_i loses row rank.
void solveRobotRows(const CooperativeModel& model, const CooperativeData& data, int i, const Eigen::VectorXd& rhs,
                    Eigen::Ref<Eigen::VectorXd> x) {
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
  const int k = model.contactDimension(i), c = model.contactOffset(i);
  const Eigen::MatrixXd A_i = data.A.block(c, offset, k, n);
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A_i);
  if (cod.rank() < k) {
    throw NumericalError("robot '" + model.robot(i).name +
                         "' is at a singular configuration: its end-effector cannot follow the object in every "
                         "direction its grasp constrains");
  }
  x = cod.solve(rhs.segment(c, k));
}

Eigen::Matrix<double, 6, 1> objectRate(const CooperativeModel& model, const Eigen::VectorXd& contact_rate, int lead,
                                       const CooperativeData& data) {
  // W_lᵀ x = contact_rate_l, W_l square (d × d) for a rigid grasp.
  const int d = model.objectDof(), c = model.contactOffset(lead);
  const Eigen::MatrixXd W_l = data.W.middleCols(c, d);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(W_l.transpose());
  COOPDYN_ASSERT(lu.isInvertible());
  return model.fromObjectComponents(lu.solve(contact_rate.segment(c, d)));
}

}  // namespace

namespace {

// Every robot but skip_robot from the object's motion; data's kinematics are those of motion.state
// (W, A at q) on entry.
void completeFollowers(const CooperativeModel& model, CooperativeData& data, ClosedChainMotion& motion,
                       int skip_robot) {
  CooperativeState& state = motion.state;
  const Eigen::VectorXd contact_velocity = data.W.transpose() * model.objectComponents(state.V_WC.toVector());
  for (int i = 0; i < model.numRobots(); ++i) {
    if (i == skip_robot) continue;
    solveRobotRows(model, data, i, contact_velocity, state.v.segment(model.jointOffset(i), model.robot(i).model.nv()));
  }
  // γ depends on q̇: update with the velocities before solving for the accelerations.
  updateClosedChainKinematics(model, data, state);
  const Eigen::VectorXd contact_acceleration = data.W.transpose() * model.objectComponents(motion.dV_WC) - data.gamma;
  for (int i = 0; i < model.numRobots(); ++i) {
    if (i == skip_robot) continue;
    solveRobotRows(model, data, i, contact_acceleration,
                   motion.ddq.segment(model.jointOffset(i), model.robot(i).model.nv()));
  }
}

}  // namespace

void completeMotionFromObject(const CooperativeModel& model, CooperativeData& data, ClosedChainMotion& motion,
                              int skip_robot) {
  const CooperativeState& state = motion.state;
  COOPDYN_DEMAND(state.q.size() == model.nv() && state.v.size() == model.nv() && motion.ddq.size() == model.nv(),
                 expectedGot("joint motion of the cooperative system (size)", model.nv(), state.q.size()));
  updateClosedChainKinematics(model, data, state);
  completeFollowers(model, data, motion, skip_robot);
}

void completeMotionFromRobot(const CooperativeModel& model, CooperativeData& data, int lead, ClosedChainMotion& motion) {
  COOPDYN_DEMAND(lead >= 0 && lead < model.numRobots(), "lead robot index out of range");
  COOPDYN_DEMAND(motion.state.q.size() == model.nv() && motion.state.v.size() == model.nv() &&
                     motion.ddq.size() == model.nv(),
                 expectedGot("joint motion of the cooperative system (size)", model.nv(), motion.state.q.size()));
  if (model.grasp(lead).contact != ContactType::kRigid) {
    throw ContractError("the object's motion follows from robot '" + model.robot(lead).name +
                        "' only for a rigid grasp");
  }
  CooperativeState& state = motion.state;
  // Object twist from the lead alone (the others' velocities do not enter A_l q̇_l).
  updateClosedChainKinematics(model, data, state);
  state.V_WC = Motion::FromVector(objectRate(model, data.A * state.v, lead, data));
  // γ_l needs V: update again, then W_lᵀ V̇ = A_l q̈_l + γ_l.
  updateClosedChainKinematics(model, data, state);
  Eigen::VectorXd contact_acceleration = data.A * motion.ddq + data.gamma;
  motion.dV_WC = objectRate(model, contact_acceleration, lead, data);
  completeFollowers(model, data, motion, lead);
}

}  // namespace coopdyn
