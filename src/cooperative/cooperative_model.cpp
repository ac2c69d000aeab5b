#include "coopdyn/cooperative/cooperative_model.hpp"

#include "coopdyn/common/error.hpp"

namespace coopdyn {

std::string planarMotionViolation(const CooperatingRobot& robot) {
  constexpr double kAxisTolerance = 1e-9;
  // n_L: the plane's normal in each link frame, constant at every configuration exactly when each
  // revolute axis is along it (turning about n keeps n) and each prismatic axis across it.
  const RobotModel& model = robot.model;
  const Eigen::Vector3d n_B = robot.X_WB.rotation().transpose() * Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> n_L(static_cast<std::size_t>(model.nv()));
  for (int j = 0; j < model.nv(); ++j) {
    const auto& joint = model.joint(j);
    const Eigen::Vector3d& n_P = joint.parent < 0 ? n_B : n_L[static_cast<std::size_t>(joint.parent)];
    const Eigen::Vector3d n_J = joint.X_PJ.rotation().transpose() * n_P;  // the axis is J's z
    const bool revolute = joint.type == JointType::kRevolute;
    const double off_plane = revolute ? n_J.head<2>().norm() : std::abs(n_J.z());
    if (off_plane > kAxisTolerance) {
      return "robot '" + robot.name + "' joint " + std::to_string(j) + " ('" + joint.name + "') " +
             (revolute ? "turns about an axis that is not the plane's normal z"
                       : "slides out of the plane") +
             ": a planar system needs robots whose joints move in the world's xy plane (revolute about z, prismatic "
             "within the plane)";
    }
    n_L[static_cast<std::size_t>(j)] = n_J;
  }
  return {};
}

CooperativeModel::CooperativeModel(std::vector<CooperatingRobot> robots, RigidObject object,
                                   std::vector<Grasp> grasps, const Eigen::Vector3d& gravity_W, bool planar)
    : robots_(std::move(robots)), object_(std::move(object)), grasps_(std::move(grasps)), gravity_W_(gravity_W),
      planar_(planar) {
  if (robots_.empty()) throw InputError("a cooperative system needs at least one robot");
  if (grasps_.size() != robots_.size()) {
    throw InputError(expectedGot("grasps (one per robot)", static_cast<long>(robots_.size()),
                                 static_cast<long>(grasps_.size())));
  }
  validateObject(object_, "object");
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    auto& robot = robots_[i];
    if (robot.end_effector < 0 || robot.end_effector >= static_cast<int>(robot.model.frames().size())) {
      throw InputError("robot '" + robot.name + "': end-effector frame index out of range");
    }
    if (planar_) {
      const std::string violation = planarMotionViolation(robot);
      if (!violation.empty()) throw InputError(violation);
    }
    robot.model = robot.model.withGravity(robot.X_WB.rotation().transpose() * gravity_W_);
    joint_offset_.push_back(nv_);
    nv_ += robot.model.nv();
    if (!(grasps_[i].friction >= 0)) throw InputError("grasp of robot '" + robot.name + "': friction must be ≥ 0");
    wrench_basis_.push_back(contactWrenchBasis(grasps_[i].contact, planar_));
    contact_offset_.push_back(num_contact_);
    num_contact_ += static_cast<int>(wrench_basis_.back().cols());
  }
}

CooperativeModel::ObjectVector CooperativeModel::objectComponents(const Eigen::Matrix<double, 6, 1>& x) const {
  ObjectVector out(objectDof());
  for (int r = 0; r < objectDof(); ++r) out[r] = x[objectRow(r)];
  return out;
}

CooperativeModel::ObjectMatrix CooperativeModel::objectBlock(const Eigen::Matrix<double, 6, 6>& X) const {
  ObjectMatrix out(objectDof(), objectDof());
  for (int r = 0; r < objectDof(); ++r) {
    for (int c = 0; c < objectDof(); ++c) out(r, c) = X(objectRow(r), objectRow(c));
  }
  return out;
}

Eigen::Matrix<double, 6, 1> CooperativeModel::fromObjectComponents(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  COOPDYN_DEMAND(x.size() == objectDof(), expectedGot("object coordinates", objectDof(), x.size()));
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  for (int r = 0; r < objectDof(); ++r) out[objectRow(r)] = x[r];
  return out;
}

std::vector<int> CooperativeModel::passiveJoints() const {
  std::vector<int> passive;
  for (int i = 0; i < numRobots(); ++i) {
    const RobotModel& arm = robot(i).model;
    for (int j = 0; j < arm.nv(); ++j) {
      if (!arm.joint(j).actuated) passive.push_back(jointOffset(i) + j);
    }
  }
  return passive;
}

int CooperativeModel::robotOfJoint(int joint) const {
  COOPDYN_DEMAND(joint >= 0 && joint < nv_, expectedGot("joint index below", nv_, joint));
  int i = numRobots() - 1;
  while (joint < jointOffset(i)) --i;
  return i;
}

std::string CooperativeModel::jointName(int joint) const {
  const int i = robotOfJoint(joint);
  return "robot '" + robot(i).name + "' joint " + std::to_string(joint - jointOffset(i));
}

int CooperativeModel::numActuated() const {
  int count = 0;
  for (const auto& robot : robots_) count += robot.model.numActuated();
  return count;
}

}  // namespace coopdyn
