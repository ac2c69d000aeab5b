// The closed chain's forward dynamics against Simbody, which solves rigid closed chains exactly,
// in motion: two arms welded to the object, the same state and torques. Simbody's Debian build
// keeps NDEBUG undefined, so this file is compiled with -UNDEBUG in its own target.
#include <random>

#include <gtest/gtest.h>
#include <Simbody.h>

#include "coopdyn/coopdyn.hpp"
#include "support/cooperative_fixtures.hpp"
#include "support/test_robots.hpp"

namespace coopdyn {
namespace {

SimTK::Transform toSimTK(const Transform& X) {
  SimTK::Mat33 R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = X.rotation()(r, c);
  }
  SimTK::Rotation rotation;
  rotation.setRotationFromApproximateMat33(R);
  return SimTK::Transform(rotation, SimTK::Vec3(X.translation().x(), X.translation().y(), X.translation().z()));
}

SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

SimTK::Body::Rigid rigidBody(const Inertia& I) {
  const Eigen::Matrix3d& J = I.inertiaAboutOrigin();
  return SimTK::Body::Rigid(SimTK::MassProperties(I.mass(), toSimTK(I.com()),
                                                  SimTK::Inertia(J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2))));
}

// Builds the same system in Simbody: each robot a chain of pins (and sliders) from its base, the
// object a free body, one weld per grasp between the end-effector frame and the grasp frame.
struct SimbodySystem {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<std::vector<SimTK::MobilizedBody>> joints;
  SimTK::MobilizedBody object;
  std::unique_ptr<SimTK::Force::DiscreteForces> applied;

  explicit SimbodySystem(const CooperativeModel& model) {
    SimTK::Force::UniformGravity(forces, matter, toSimTK(model.gravity()));
    applied = std::make_unique<SimTK::Force::DiscreteForces>(forces, matter);
    // A light body: Simbody wants the object's inertia about its frame's origin.
    object = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), rigidBody(model.object().inertiaInObjectFrame()),
                                        SimTK::Transform());
    for (int i = 0; i < model.numRobots(); ++i) {
      const auto& robot = model.robot(i);
      std::vector<SimTK::MobilizedBody> chain;
      for (int j = 0; j < robot.model.nv(); ++j) {
        const auto& joint = robot.model.joint(j);
        SimTK::MobilizedBody& parent = joint.parent < 0 ? matter.Ground() : chain[static_cast<std::size_t>(joint.parent)];
        const Transform X_PF = joint.parent < 0 ? robot.X_WB * joint.X_PJ : joint.X_PJ;
        if (joint.type == JointType::kRevolute) {
          chain.push_back(SimTK::MobilizedBody::Pin(parent, toSimTK(X_PF), rigidBody(robot.model.link(j).inertia),
                                                    SimTK::Transform()));
        } else {
          // Simbody slides along x: turn x onto the joint's z on both sides, X_PB = X_PF Tz(q).
          const Transform z_from_x = Transform::Rotation(rotationY(-M_PI / 2));
          chain.push_back(SimTK::MobilizedBody::Slider(parent, toSimTK(X_PF * z_from_x), rigidBody(robot.model.link(j).inertia),
                                                       toSimTK(z_from_x)));
        }
      }
      const auto& ee = robot.model.frame(robot.end_effector);
      SimTK::Constraint::Weld(chain[static_cast<std::size_t>(ee.link)], toSimTK(ee.X_LF), object,
                              toSimTK(model.grasp(i).X_OG));
      joints.push_back(chain);
    }
    system.realizeTopology();
  }

  // Joint accelerations and the object's [a_C; α] for the state and torques.
  std::pair<Eigen::VectorXd, Eigen::Matrix<double, 6, 1>> forwardDynamics(const CooperativeModel& model,
                                                                          const CooperativeState& state,
                                                                          const Eigen::VectorXd& tau) {
    SimTK::State s = system.getDefaultState();
    const Eigen::Vector3d p_WC = state.X_WO.transformPoint(model.object().com_O);
    const Eigen::Vector3d& omega = state.V_WC.angular();
    const Eigen::Vector3d v_O = state.V_WC.linear() + omega.cross(state.X_WO.translation() - p_WC);
    object.setQToFitTransform(s, toSimTK(state.X_WO));
    object.setUToFitVelocity(s, SimTK::SpatialVec(toSimTK(omega), toSimTK(v_O)));
    SimTK::Vector mobility_forces(matter.getNumMobilities(), 0.0);
    for (int i = 0; i < model.numRobots(); ++i) {
      for (int j = 0; j < model.robot(i).model.nv(); ++j) {
        auto& body = joints[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        const int k = model.jointOffset(i) + j;
        body.setOneQ(s, 0, state.q[k]);
        body.setOneU(s, 0, state.v[k]);
        body.applyOneMobilityForce(s, 0, tau[k], mobility_forces);
      }
    }
    applied->setAllMobilityForces(s, mobility_forces);
    system.realize(s, SimTK::Stage::Acceleration);
    Eigen::VectorXd ddq(model.nv());
    for (int i = 0; i < model.numRobots(); ++i) {
      for (int j = 0; j < model.robot(i).model.nv(); ++j) {
        ddq[model.jointOffset(i) + j] = joints[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].getOneUDot(s, 0);
      }
    }
    const SimTK::SpatialVec A = object.getBodyAcceleration(s);  // [α; a of O's origin], ground
    const Eigen::Vector3d alpha(A[0][0], A[0][1], A[0][2]);
    const Eigen::Vector3d a_O(A[1][0], A[1][1], A[1][2]);
    const Eigen::Vector3d r = p_WC - state.X_WO.translation();
    Eigen::Matrix<double, 6, 1> dV;
    dV << a_O + alpha.cross(r) + omega.cross(omega.cross(r)), alpha;
    return {ddq, dV};
  }
};

class VsSimbody : public ::testing::TestWithParam<std::string> {};

// Both solve the same rigid equations; the tolerance leaves room for Simbody's own projection
// of the 12 redundant-free constraint equations and for differences in rounding (1e-9 relative).
TEST_P(VsSimbody, ForwardDynamicsInMotionAgrees) {
  test::CooperativeFixture f = GetParam() == "planar"    ? test::twoPlanarArmsHoldingBar()
                               : GetParam() == "hexapod" ? test::hexapodHoldingPlate()
                                                         : test::twoPuma560HoldingBox(true, test::physicalPuma560());
  SimbodySystem simbody(f.model);
  CooperativeData data(f.model);
  std::mt19937 rng(21);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial) {
    test::setRandomClosedChainVelocity(f.model, data, f.state, rng, 1.0);
    const Eigen::VectorXd tau = Eigen::VectorXd::NullaryExpr(f.model.nv(), [&] { return 4 * normal(rng); });
    closedChainForwardDynamics(f.model, data, f.state, tau);
    const auto [ddq, dV] = simbody.forwardDynamics(f.model, f.state, tau);
    EXPECT_LT((data.ddq - ddq).norm(), 1e-9 * std::max(1.0, ddq.norm())) << "coopdyn " << data.ddq.transpose()
                                                                         << "\nSimbody " << ddq.transpose();
    EXPECT_LT((data.dV_WC - dV).norm(), 1e-9 * std::max(1.0, dV.norm())) << "coopdyn " << data.dV_WC.transpose()
                                                                         << "\nSimbody " << dV.transpose();
  }
}

// The hexapod: six legs of universal, prismatic and spherical joints holding the plate, 36
// joints and 36 constraint equations (Mattone & De Luca's parallel platform, built as a chain).
INSTANTIATE_TEST_SUITE_P(Systems, VsSimbody, ::testing::Values("planar", "puma560", "hexapod"));

}  // namespace
}  // namespace coopdyn
