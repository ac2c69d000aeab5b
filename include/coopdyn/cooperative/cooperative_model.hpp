// L robots whose end-effectors hold one rigid object: the closed-chain system of the
// cooperative layer. Robot i holds the object at grasp i. Frames: W world, B_i robot i's base
// (its frame 0), E_i its end-effector, O the object, C the object's centre of mass (O's axes),
// G_i grasp i (on the object).
//
// The state is maximal: every robot's joints and the object's pose and twist. Contact wrenches
// F (all grasps stacked, each in its contact basis) are what robot i exerts on the object.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopdyn/cooperative/contact.hpp"
#include "coopdyn/cooperative/rigid_object.hpp"
#include "coopdyn/model/robot_model.hpp"

namespace coopdyn {

struct CooperatingRobot {
  std::string name;
  RobotModel model;  ///< its gravity is set from the system's, in the robot's base frame
  Transform X_WB;    ///< base pose in the world
  int end_effector;  ///< frame index of E_i in `model`
};

struct Grasp {
  Transform X_OG;                             ///< grasp frame G in the object frame O
  ContactType contact = ContactType::kRigid;  ///< how E holds the object at G
  double friction = 0;                        ///< Coulomb coefficient μ (non-rigid contacts)
};

/// Why a robot cannot take part in a planar system (the world's xy plane), or empty when it can:
/// every revolute joint must turn about the plane's normal z and every prismatic joint slide
/// within the plane, at every configuration (checked along the chain from the base, to 1e-9 in the
/// unit axis). Names the first joint that does not, counted from 0.
std::string planarMotionViolation(const CooperatingRobot& robot);

class CooperativeModel {
 public:
  /// Robot i holds the object at grasps[i]. Throws InputError for inconsistent input, and in a
  /// planar system for a robot whose joints leave the plane (planarMotionViolation).
  CooperativeModel(std::vector<CooperatingRobot> robots, RigidObject object, std::vector<Grasp> grasps,
                   const Eigen::Vector3d& gravity_W, bool planar);

  int numRobots() const { return static_cast<int>(robots_.size()); }
  const CooperatingRobot& robot(int i) const { return robots_[static_cast<std::size_t>(i)]; }
  const Grasp& grasp(int i) const { return grasps_[static_cast<std::size_t>(i)]; }
  const RigidObject& object() const { return object_; }
  const Eigen::Vector3d& gravity() const { return gravity_W_; }
  bool planar() const { return planar_; }

  /// Joints of all robots, N = Σ n_i; robot i's come at jointOffset(i).
  int nv() const { return nv_; }
  int jointOffset(int robot) const { return joint_offset_[static_cast<std::size_t>(robot)]; }
  int numActuated() const;
  /// The stacked indices of the passive joints.
  std::vector<int> passiveJoints() const;
  /// The robot a stacked joint belongs to.
  int robotOfJoint(int joint) const;
  /// Joint `joint` of the stacked system in the user's terms: "robot 'left' joint 2", counted from 0
  /// within the robot as everywhere a user names a joint (faults, passive_joints, CSV columns j0 …).
  std::string jointName(int joint) const;
  /// Contact wrench components, K = Σ k_i; grasp i's come at contactOffset(i).
  int numContactComponents() const { return num_contact_; }
  int contactOffset(int grasp) const { return contact_offset_[static_cast<std::size_t>(grasp)]; }
  int contactDimension(int grasp) const { return static_cast<int>(wrench_basis_[static_cast<std::size_t>(grasp)].cols()); }
  /// Basis B_i of grasp i's contact wrench, 6 × k_i in G's axes.
  const WrenchBasis& wrenchBasis(int grasp) const { return wrench_basis_[static_cast<std::size_t>(grasp)]; }
  /// Degrees of freedom of the object: 6, or 3 in the plane (x, y, rotation about z).
  int objectDof() const { return planar_ ? 3 : 6; }
  /// Row of the 6-vector [linear; angular] kept by object coordinate r (0..objectDof()-1).
  int objectRow(int r) const { return planar_ ? (r < 2 ? r : 5) : r; }

  using ObjectVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  using ObjectMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  /// The object coordinates (d) of a 6-vector [linear; angular].
  ObjectVector objectComponents(const Eigen::Matrix<double, 6, 1>& x) const;
  /// The object block (d × d) of a 6 × 6 matrix.
  ObjectMatrix objectBlock(const Eigen::Matrix<double, 6, 6>& X) const;
  /// A 6-vector from object coordinates, zero in the rows a planar object does not use.
  Eigen::Matrix<double, 6, 1> fromObjectComponents(const Eigen::Ref<const Eigen::VectorXd>& x) const;

 private:
  std::vector<CooperatingRobot> robots_;
  RigidObject object_;
  std::vector<Grasp> grasps_;
  std::vector<WrenchBasis> wrench_basis_;
  Eigen::Vector3d gravity_W_;
  bool planar_;
  int nv_ = 0;
  int num_contact_ = 0;
  std::vector<int> joint_offset_;
  std::vector<int> contact_offset_;
};

/// The system's state: joints of every robot stacked, and the object's pose and twist.
struct CooperativeState {
  Eigen::VectorXd q;  ///< N: joint positions
  Eigen::VectorXd v;  ///< N: joint velocities
  Transform X_WO;     ///< object pose
  Motion V_WC;        ///< object twist: [velocity of C; angular velocity], world axes
};

}  // namespace coopdyn
