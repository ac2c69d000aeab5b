// Orocos KDL as a test oracle: chains built straight from a DH table (KDL::Frame::DH) or from a
// urdfdom parse, never from coopdyn's own model, so that the comparison is independent.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <kdl/chain.hpp>

#include "coopdyn/model/dh.hpp"

namespace coopdyn::test {

KDL::Chain kdlChainFromStandardDh(const std::vector<DhRow>& rows);
/// The chain from the URDF's root to `tip_link`.
KDL::Chain kdlChainFromUrdf(const std::string& xml, const std::string& tip_link);

struct KdlResults {
  Eigen::VectorXd tau;         ///< RNEA with the given external wrenches (in segment tip frames)
  Eigen::MatrixXd M;           ///< JntToMass
  Eigen::VectorXd coriolis;    ///< JntToCoriolis (C q̇)
  Eigen::VectorXd gravity;     ///< JntToGravity
  Eigen::VectorXd ddq;         ///< ChainFdSolver_RNE at τ = tau_forward
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;  ///< tip Jacobian, base axes, reference point at the tip
  Eigen::Matrix<double, 6, 1> Jdot_qdot;       ///< J̇q̇ (hybrid), [linear; angular]
  Eigen::Matrix4d X_0T;                        ///< tip pose
};

/// `wrenches_tip` holds one [f; n] per segment (tip frame, tip origin); empty means zero.
KdlResults kdlCompute(const KDL::Chain& chain, const Eigen::Vector3d& gravity, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& v, const Eigen::VectorXd& a, const Eigen::VectorXd& tau_forward,
                      const std::vector<Eigen::Matrix<double, 6, 1>>& wrenches_tip);

}  // namespace coopdyn::test
