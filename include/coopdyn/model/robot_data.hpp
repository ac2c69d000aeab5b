// Work space of the single-robot algorithms for one RobotModelTpl: everything is allocated here,
// once, so the algorithms do not allocate. One data object per arm per thread.
// Frames: "0" is the robot's base frame, L a link frame, F a named frame.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "coopdyn/model/robot_model.hpp"

namespace coopdyn {

template <typename Scalar>
struct RobotDataTpl {
  using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Matrix6X = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>;
  using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;
  using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
  using Motion = MotionTpl<Scalar>;
  using Force = ForceTpl<Scalar>;
  using Inertia = InertiaTpl<Scalar>;
  using ArticulatedInertia = ArticulatedInertiaTpl<Scalar>;
  using Transform = TransformTpl<Scalar>;

  explicit RobotDataTpl(const RobotModelTpl<Scalar>& model);

  std::uint64_t model_tree_id;  ///< the kinematicTreeId of the model it was made for

  // Joint placements (updateJointPlacements, the first step of every algorithm).
  VectorX cos_q;                ///< nv: cos q_i (unused for prismatic joints)
  VectorX sin_q;                ///< nv: sin q_i (unused for prismatic joints)
  std::vector<Transform> X_PL;  ///< nv: pose of link i in its parent link (frame 0 for roots)

  // Kinematics.
  std::vector<Transform> X_0L;  ///< nv: pose of link i in frame 0 (forwardKinematics, updateLinkPlacements, and
                                ///< every recursion that needs it: aba, computeAllTerms, groundFrameKinematics)
  std::vector<Transform> X_0F;  ///< nframes: pose of frame k in frame 0 (updateFramePlacements)
  std::vector<Motion> v;        ///< nv: spatial velocity of link i, in link i (forwardKinematics with q̇, rnea)
  std::vector<Motion> a;        ///< nv: spatial acceleration of link i without gravity, in link i
                                ///< (forwardKinematics with q̇ and q̈)
  std::vector<Motion> S;        ///< nv: motion subspace of joint i, in link i (constant: set by the constructor)

  // Inverse dynamics (rnea).
  std::vector<Motion> a_gravity;  ///< nv: a[i] − g, in link i (RNEA's trick for gravity)
  std::vector<Force> f;           ///< nv: wrench across joint i from parent onto link i, in link i (rnea)
  std::vector<Force> f_0;         ///< nv: the same in frame 0's axes about its origin (computeAllTerms)
  VectorX tau;                    ///< nv: joint torques (N m) or forces (N) (rnea; C q̇ + g by computeAllTerms)

  // Mass matrix (crba) and Coriolis matrix (coriolisMatrix).
  std::vector<Inertia> Ic;    ///< nv: composite inertia of the subtree at link i, in link i (crba)
  std::vector<Inertia> Ic_0;  ///< nv: the same in frame 0's axes about its origin (computeAllTerms)
  MatrixX M;                ///< nv × nv: joint-space mass matrix, both triangles filled (crba, computeAllTerms)
  MatrixX C;                ///< nv × nv: Coriolis matrix with Ṁ − 2C skew-symmetric (coriolisMatrix)

  // Ground-frame recursions (aba, computeAllTerms, groundFrameKinematics), in frame 0's axes about
  // its origin.
  std::vector<Motion> S_0;  ///< nv: motion subspace of joint i
  std::vector<Motion> v_0;  ///< nv: spatial velocity of link i
  std::vector<Motion> c_0;  ///< nv: velocity-product acceleration v_i × S_i q̇_i (aba)
  std::vector<Motion> a_0;  ///< nv: spatial acceleration of link i: with gravity as a base acceleration
                            ///< −g (aba), or at q̈ = 0 without gravity (computeAllTerms, groundFrameKinematics)
  // Articulated-body recursion (aba), in frame 0's axes about its origin.
  std::vector<ArticulatedInertia> IA;  ///< nv: articulated-body inertia of link i (then Ia = IA − U Uᵀ / D, D = joint_inertia)
  std::vector<Force> pA;               ///< nv: articulated bias force of link i
  std::vector<Force> U;                ///< nv: IA S of joint i
  VectorX joint_inertia;    ///< nv: D_i = S_iᵀ IA_i S_i, the articulated inertia about joint i (Featherstone 7.40)
  VectorX u;                ///< nv: τ_i − Sᵀ pA_i
  VectorX ddq;              ///< nv: joint accelerations

  // Jacobians.
  Matrix6X J;       ///< 6 × nv: last frame Jacobian, [linear; angular] rows (computeFrameJacobian, inverseKinematics)
  Matrix6X dJ;      ///< 6 × nv: J̇ of one link, base axes (coriolisMatrix's work space)
  Matrix6X J0;      ///< 6 × nv: spatial Jacobian of one link, frame 0 at 0's origin (coriolisMatrix's work space)
  VectorX scratch;  ///< nv: frameAccelerationBias's work space
};

using RobotData = RobotDataTpl<double>;
extern template struct RobotDataTpl<double>;

}  // namespace coopdyn
