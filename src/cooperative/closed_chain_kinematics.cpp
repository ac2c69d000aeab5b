#include "coopdyn/cooperative/closed_chain_kinematics.hpp"

#include <sstream>

#include <Eigen/SVD>

#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/common/numerics.hpp"
#include "grasp_kinematics.hpp"

namespace coopdyn {

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// blockdiag(R, R) applied to the columns of B (6 × k).
WrenchBasis rotateBasis(const Eigen::Matrix3d& R, const WrenchBasis& B) {
  WrenchBasis out(6, B.cols());
  out.topRows<3>().noalias() = R * B.topRows<3>();
  out.bottomRows<3>().noalias() = R * B.bottomRows<3>();
  return out;
}

Vector6 stack(const Eigen::Vector3d& top, const Eigen::Vector3d& bottom) {
  Vector6 v;
  v << top, bottom;
  return v;
}

}  // namespace

namespace detail {

namespace {

// A rigid grasp in space: B^W = blockdiag(R_WG, R_WG), so W_i = [[R_WG, 0], [S(r) R_WG, R_WG]] and
// A_i = blockdiag(R_GB, R_GB) J, with J the end-effector Jacobian in the axes of the robot's base.
void rigidGraspMatrices(const CooperativeModel& model, CooperativeData& data, int i, const Eigen::Vector3d& r) {
  const auto k = static_cast<std::size_t>(i);
  const RobotData& rd = data.robot[k];
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i), c = model.contactOffset(i);
  const Eigen::Matrix3d& R_WG = data.X_WG[k].rotation();
  data.W_full.block<3, 3>(0, c) = R_WG;
  data.W_full.block<3, 3>(0, c + 3).setZero();
  data.W_full.block<3, 3>(3, c).noalias() = skew(r) * R_WG;
  data.W_full.block<3, 3>(3, c + 3) = R_WG;
  const Eigen::Matrix3d R_GB = R_WG.transpose() * model.robot(i).X_WB.rotation();
  for (int j = 0; j < n; ++j) {
    data.A.block<3, 1>(c, offset + j).noalias() = R_GB * rd.J.col(j).head<3>();
    data.A.block<3, 1>(c + 3, offset + j).noalias() = R_GB * rd.J.col(j).tail<3>();
  }
}

// Any contact: W_i = [[1, 0], [S(r), 1]] B^W (wrench at C from the contact components) and
// A_i = B^Wᵀ J_W with J_W = blockdiag(R_WB, R_WB) J.
void generalGraspMatrices(const CooperativeModel& model, CooperativeData& data, int i, const Eigen::Vector3d& r,
                          const WrenchBasis& B_W) {
  RobotData& rd = data.robot[static_cast<std::size_t>(i)];
  const int n = model.robot(i).model.nv(), offset = model.jointOffset(i);
  const int kc = model.contactDimension(i), c = model.contactOffset(i);
  const Eigen::Matrix3d& R_WB = model.robot(i).X_WB.rotation();
  rd.J0.topRows<3>().noalias() = R_WB * rd.J.topRows<3>();
  rd.J0.bottomRows<3>().noalias() = R_WB * rd.J.bottomRows<3>();
  data.W_full.block(0, c, 3, kc) = B_W.topRows<3>();
  for (int col = 0; col < kc; ++col) {
    data.W_full.block<3, 1>(3, c + col) = r.cross(B_W.block<3, 1>(0, col)) + B_W.block<3, 1>(3, col);
  }
  data.A.block(c, offset, kc, n).noalias() = B_W.transpose() * rd.J0;
}

}  // namespace

void graspKinematicsFromRobotData(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state,
                                  bool with_rates) {
  const Eigen::Vector3d p_WC = state.X_WO.transformPoint(model.object().com_O);
  const Eigen::Vector3d& v_C = state.V_WC.linear();
  const Eigen::Vector3d& omega = state.V_WC.angular();
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CooperatingRobot& robot = model.robot(i);
    RobotData& rd = data.robot[k];
    const Eigen::Matrix3d& R_WB = robot.X_WB.rotation();
    const Transform& X_0E = updateFramePlacement(robot.model, rd, robot.end_effector);
    data.X_WE[k] = robot.X_WB * X_0E;
    frameJacobian(robot.model, rd, robot.end_effector, ReferenceFrame::kBase, rd.J);

    // Grasp frame on the object and its lever arm from C; W_i and A_i.
    data.X_WG[k] = state.X_WO * model.grasp(i).X_OG;
    const Eigen::Vector3d r = data.X_WG[k].translation() - p_WC;
    data.r_CG[k] = r;
    const Eigen::Matrix3d& R_WG = data.X_WG[k].rotation();
    const int kc = model.contactDimension(i), c = model.contactOffset(i);
    const bool rigid_in_space = kc == 6;
    const WrenchBasis B_W = rigid_in_space ? WrenchBasis() : rotateBasis(R_WG, model.wrenchBasis(i));
    if (rigid_in_space) {
      rigidGraspMatrices(model, data, i, r);
    } else {
      generalGraspMatrices(model, data, i, r, B_W);
    }
    if (!with_rates) continue;

    // Twists, J̇q̇ and γ, closure errors, all in world axes. The end-effector's twist and J̇q̇ are
    // its link's ground-frame velocity and bias acceleration at the end-effector's origin.
    const int link = robot.model.frame(robot.end_effector).link;
    const Motion& v_0 = link < 0 ? Motion::Zero() : rd.v_0[static_cast<std::size_t>(link)];
    const Motion& a_0 = link < 0 ? Motion::Zero() : rd.a_0[static_cast<std::size_t>(link)];
    const Eigen::Vector3d v_E = R_WB * v_0.pointVelocity(X_0E.translation()), omega_E = R_WB * v_0.angular();
    data.V_E[k] << v_E, omega_E;
    // V_E − V_G with V_G = [v_C + ω × r; ω]; the classical acceleration bias of E relative to the
    // grasp point's, ω × (ω × r).
    const Eigen::Vector3d relative_v = v_E - (v_C + omega.cross(r)), relative_omega = omega_E - omega;
    const Eigen::Vector3d relative_bias_linear =
        R_WB * a_0.pointAcceleration(v_0, X_0E.translation()) - omega.cross(omega.cross(r));
    const Eigen::Vector3d relative_bias_angular = R_WB * a_0.angular();
    data.closure_error[k] << data.X_WE[k].translation() - data.X_WG[k].translation(),
        orientationError<double>(data.X_WE[k].rotation(), R_WG);
    // γ = B^Wᵀ (J̇q̇ − a_G,bias) + Ḃ^Wᵀ (V_E − V_G), with Ḃ^W = S(ω) B^W; ė = B^Wᵀ (V_E − V_G); e = B^Wᵀ e_W.
    if (rigid_in_space) {
      // B^Wᵀ x = [R_WGᵀ x_top; R_WGᵀ x_bottom] and Ḃ^Wᵀ x = −B^Wᵀ [ω × x_top; ω × x_bottom].
      const Eigen::Matrix3d R_GW = R_WG.transpose();
      data.gamma.segment<3>(c).noalias() = R_GW * (relative_bias_linear - omega.cross(relative_v));
      data.gamma.segment<3>(c + 3).noalias() = R_GW * (relative_bias_angular - omega.cross(relative_omega));
      data.constraint_velocity.segment<3>(c).noalias() = R_GW * relative_v;
      data.constraint_velocity.segment<3>(c + 3).noalias() = R_GW * relative_omega;
      data.constraint_position.segment<3>(c).noalias() = R_GW * data.closure_error[k].head<3>();
      data.constraint_position.segment<3>(c + 3).noalias() = R_GW * data.closure_error[k].tail<3>();
      continue;
    }
    const WrenchBasis dB_W = rotateBasis(skew(omega), B_W);
    const Vector6 relative_twist = stack(relative_v, relative_omega);
    data.gamma.segment(c, kc).noalias() = B_W.transpose() * stack(relative_bias_linear, relative_bias_angular);
    data.gamma.segment(c, kc).noalias() += dB_W.transpose() * relative_twist;
    data.constraint_velocity.segment(c, kc).noalias() = B_W.transpose() * relative_twist;
    data.constraint_position.segment(c, kc).noalias() = B_W.transpose() * data.closure_error[k];
  }
  if (model.objectDof() == 6) {
    data.W = data.W_full;
  } else {
    for (int r = 0; r < model.objectDof(); ++r) data.W.row(r) = data.W_full.row(model.objectRow(r));
  }
}

}  // namespace detail

void updateClosedChainKinematics(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state) {
  demandDataFor(model, data);
  COOPDYN_DEMAND(state.q.size() == model.nv() && state.v.size() == model.nv(),
                 expectedGot("joint state of the cooperative system (size)", model.nv(), state.q.size()));
  for (int i = 0; i < model.numRobots(); ++i) {
    const CooperatingRobot& robot = model.robot(i);
    RobotData& rd = data.robot[static_cast<std::size_t>(i)];
    const int n = robot.model.nv(), offset = model.jointOffset(i);
    groundFrameKinematics(robot.model, rd, state.q.segment(offset, n), state.v.segment(offset, n));
  }
  detail::graspKinematicsFromRobotData(model, data, state, true);
}

void updateGraspMatrices(const CooperativeModel& model, CooperativeData& data, const CooperativeState& state) {
  demandDataFor(model, data);
  detail::graspKinematicsFromRobotData(model, data, state, false);
}

const Eigen::MatrixXd& graspMatrix(const CooperativeData& data) { return data.W; }

double contactJacobianConditioning(const CooperativeModel& model, const CooperativeData& data, int robot) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(data.A.block(model.contactOffset(robot), model.jointOffset(robot),
                                                           model.contactDimension(robot), model.robot(robot).model.nv()));
  const auto& sigma = svd.singularValues();
  return sigma.size() == 0 || !(sigma[0] > 0) ? 0.0 : sigma[sigma.size() - 1] / sigma[0];
}

ClosedChainMobility closedChainMobility(const CooperativeModel& model, const CooperativeData& data, double tolerance) {
  const int N = model.nv(), d = model.objectDof(), K = model.numContactComponents();
  Eigen::MatrixXd constraint(K, N + d);
  constraint.leftCols(N) = data.A;
  constraint.rightCols(d) = -data.W.transpose();
  ClosedChainMobility result;
  result.constraint_rank = numericalRank(constraint, tolerance);
  result.mobility = N + d - result.constraint_rank;
  result.grasp_rank = numericalRank(data.W, tolerance);
  result.internal_force_dimension = K - result.grasp_rank;
  return result;
}

std::string describeUnresistedMotion(const CooperativeModel& model, const CooperativeData& data,
                                     const CooperativeState& state, double tolerance) {
  const int d = model.objectDof();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(data.W, Eigen::ComputeFullU);
  const int rank = numericalRank(svd.singularValues(), tolerance);
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  const auto clean = [](Eigen::Vector3d x) {  // no "-0.000"
    for (int i = 0; i < 3; ++i) x[i] = std::abs(x[i]) < 5e-4 ? 0.0 : x[i];
    return x;
  };
  const Eigen::Vector3d p_WC = state.X_WO.transformPoint(model.object().com_O);
  for (int c = rank; c < d; ++c) {
    // A free twist u = [v; ω] at C (object rows embedded in 6-D).
    Eigen::Matrix<double, 6, 1> u = Eigen::Matrix<double, 6, 1>::Zero();
    for (int r = 0; r < d; ++r) u[model.objectRow(r)] = svd.matrixU()(r, c);
    // A free twist's sign is arbitrary: make its dominant component positive.
    Eigen::Index dominant = 0;
    u.cwiseAbs().maxCoeff(&dominant);
    if (u[dominant] < 0) u = -u;
    const Eigen::Vector3d v = u.head<3>(), omega = u.tail<3>();
    if (!out.str().empty()) out << "; ";
    if (omega.norm() > 1e-6 * std::max(1.0, v.norm())) {
      const Eigen::Vector3d point = clean(p_WC + omega.cross(v) / omega.squaredNorm());
      const Eigen::Vector3d axis = clean(omega.normalized());
      out << "free to rotate about the axis through (" << point.x() << ", " << point.y() << ", " << point.z()
          << ") m along (" << axis.x() << ", " << axis.y() << ", " << axis.z() << ")";
    } else {
      const Eigen::Vector3d direction = clean(v.normalized());
      out << "free to translate along (" << direction.x() << ", " << direction.y() << ", " << direction.z() << ")";
    }
  }
  return out.str().empty() ? std::string() : "the grasps leave the object " + out.str();
}

Transform objectPoseFromRobot(const CooperativeModel& model, const CooperativeData& data, int robot) {
  if (model.grasp(robot).contact != ContactType::kRigid) {
    throw ContractError("the object's pose follows from robot '" + model.robot(robot).name + "' only for a rigid grasp");
  }
  return data.X_WE[static_cast<std::size_t>(robot)] * model.grasp(robot).X_OG.inverse();
}

Motion objectTwistFromRobot(const CooperativeModel& model, const CooperativeData& data, int robot) {
  const Transform X_WO = objectPoseFromRobot(model, data, robot);
  const auto& V_E = data.V_E[static_cast<std::size_t>(robot)];
  const Eigen::Vector3d omega = V_E.tail<3>();
  const Eigen::Vector3d p_WC = X_WO.transformPoint(model.object().com_O);
  const Eigen::Vector3d r = data.X_WE[static_cast<std::size_t>(robot)].translation() - p_WC;
  // v_C = v_E − ω × r
  return Motion(V_E.head<3>() - omega.cross(r), omega);
}

std::pair<double, double> maxClosureError(const CooperativeModel& model, const CooperativeData& data) {
  double position = 0, angle = 0;
  for (int i = 0; i < model.numRobots(); ++i) {
    const auto& B = model.wrenchBasis(i);
    const auto& e = data.closure_error[static_cast<std::size_t>(i)];
    // Constrained parts only: in G's axes, the components the basis selects.
    const Eigen::Matrix3d R_GW = data.X_WG[static_cast<std::size_t>(i)].rotation().transpose();
    const Eigen::Vector3d e_p = R_GW * e.head<3>(), e_r = R_GW * e.tail<3>();
    const Eigen::VectorXd p_sel = B.topRows<3>().transpose() * e_p;
    const Eigen::VectorXd r_sel = B.bottomRows<3>().transpose() * e_r;
    position = std::max(position, p_sel.size() ? p_sel.norm() : 0.0);
    angle = std::max(angle, r_sel.size() ? r_sel.norm() : 0.0);
  }
  return {position, angle};
}

}  // namespace coopdyn
