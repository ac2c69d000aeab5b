#include "support/kdl_oracle.hpp"

#include <stdexcept>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <urdf_parser/urdf_parser.h>

namespace coopdyn::test {

namespace {

KDL::JntArray toJnt(const Eigen::VectorXd& x) {
  KDL::JntArray out(static_cast<unsigned>(x.size()));
  for (int i = 0; i < x.size(); ++i) out(static_cast<unsigned>(i)) = x[i];
  return out;
}

Eigen::VectorXd fromJnt(const KDL::JntArray& x) {
  Eigen::VectorXd out(x.rows());
  for (unsigned i = 0; i < x.rows(); ++i) out[i] = x(i);
  return out;
}

KDL::Frame kdlFrame(const urdf::Pose& pose) {
  return KDL::Frame(KDL::Rotation::Quaternion(pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w),
                    KDL::Vector(pose.position.x, pose.position.y, pose.position.z));
}

KDL::RigidBodyInertia kdlInertia(const urdf::Link& link) {
  if (!link.inertial) return KDL::RigidBodyInertia::Zero();
  const auto& in = *link.inertial;
  const KDL::Frame X = kdlFrame(in.origin);
  // Inertia about the centre of mass in the inertial frame's axes, then rotated into the link's.
  const KDL::RigidBodyInertia at_com(in.mass, KDL::Vector::Zero(),
                                     KDL::RotationalInertia(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz));
  return X * at_com;
}

void check(int status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("KDL failed in ") + what);
}

}  // namespace

KDL::Chain kdlChainFromStandardDh(const std::vector<DhRow>& rows) {
  KDL::Chain chain;
  for (const DhRow& row : rows) {
    const auto& c = row.inertia.com();
    const auto& I = row.inertia.inertiaAboutCom();
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(row.a, row.alpha, row.d, row.theta),
                                  KDL::RigidBodyInertia(row.inertia.mass(), KDL::Vector(c.x(), c.y(), c.z()),
                                                        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1),
                                                                               I(0, 2), I(1, 2)))));
  }
  return chain;
}

KDL::Chain kdlChainFromUrdf(const std::string& xml, const std::string& tip_link) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw std::runtime_error("urdfdom could not parse the test URDF");
  std::vector<urdf::LinkConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = model->getLink(tip_link); link && link->getParent(); link = link->getParent()) {
    path.insert(path.begin(), link);
  }
  KDL::Chain chain;
  for (const auto& link : path) {
    const auto& joint = *link->parent_joint;
    const KDL::Frame X_PJ = kdlFrame(joint.parent_to_joint_origin_transform);
    const KDL::Vector axis = X_PJ.M * KDL::Vector(joint.axis.x, joint.axis.y, joint.axis.z);
    KDL::Joint kdl_joint(joint.name, KDL::Joint::None);
    if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS) {
      kdl_joint = KDL::Joint(joint.name, X_PJ.p, axis, KDL::Joint::RotAxis);
    } else if (joint.type == urdf::Joint::PRISMATIC) {
      kdl_joint = KDL::Joint(joint.name, X_PJ.p, axis, KDL::Joint::TransAxis);
    }
    chain.addSegment(KDL::Segment(link->name, kdl_joint, X_PJ, kdlInertia(*link)));
  }
  return chain;
}

KdlResults kdlCompute(const KDL::Chain& chain, const Eigen::Vector3d& gravity, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& v, const Eigen::VectorXd& a, const Eigen::VectorXd& tau_forward,
                      const std::vector<Eigen::Matrix<double, 6, 1>>& wrenches_tip) {
  const unsigned n = chain.getNrOfJoints();
  const KDL::Vector g(gravity.x(), gravity.y(), gravity.z());
  const KDL::JntArray kq = toJnt(q), kv = toJnt(v), ka = toJnt(a);
  KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  for (std::size_t s = 0; s < wrenches_tip.size(); ++s) {
    const auto& w = wrenches_tip[s];
    f_ext[s] = KDL::Wrench(KDL::Vector(w[0], w[1], w[2]), KDL::Vector(w[3], w[4], w[5]));
  }
  KdlResults out;
  KDL::JntArray tau(n);
  KDL::ChainIdSolver_RNE id(chain, g);
  check(id.CartToJnt(kq, kv, ka, f_ext, tau), "ChainIdSolver_RNE");
  out.tau = fromJnt(tau);

  KDL::ChainDynParam params(chain, g);
  KDL::JntSpaceInertiaMatrix M(n);
  check(params.JntToMass(kq, M), "JntToMass");
  out.M = M.data;
  KDL::JntArray coriolis(n), grav(n);
  check(params.JntToCoriolis(kq, kv, coriolis), "JntToCoriolis");
  check(params.JntToGravity(kq, grav), "JntToGravity");
  out.coriolis = fromJnt(coriolis);
  out.gravity = fromJnt(grav);

  KDL::ChainFdSolver_RNE fd(chain, g);
  KDL::JntArray ddq(n);
  const KDL::Wrenches no_wrench(chain.getNrOfSegments(), KDL::Wrench::Zero());
  check(fd.CartToJnt(kq, kv, toJnt(tau_forward), no_wrench, ddq), "ChainFdSolver_RNE");
  out.ddq = fromJnt(ddq);

  KDL::Jacobian J(n);
  KDL::ChainJntToJacSolver jac(chain);
  check(jac.JntToJac(kq, J), "ChainJntToJacSolver");
  out.J = J.data;
  KDL::ChainJntToJacDotSolver jacdot(chain);
  KDL::Twist Jdq;
  check(jacdot.JntToJacDot(KDL::JntArrayVel(kq, kv), Jdq), "ChainJntToJacDotSolver");
  out.Jdot_qdot << Jdq.vel.x(), Jdq.vel.y(), Jdq.vel.z(), Jdq.rot.x(), Jdq.rot.y(), Jdq.rot.z();

  KDL::Frame X;
  KDL::ChainFkSolverPos_recursive fk(chain);
  check(fk.JntToCart(kq, X), "ChainFkSolverPos_recursive");
  out.X_0T.setIdentity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.X_0T(r, c) = X.M(r, c);
    out.X_0T(r, 3) = X.p(r);
  }
  return out;
}

}  // namespace coopdyn::test
