// The closed chain at rest against MuJoCo: its soft welds (solimp 0.9999) agree to about 1e-5,
// and a rigid KKT solve from MuJoCo's own M, bias forces and constraint Jacobian agrees to
// rounding. In motion MuJoCo leaves out J̇q̇, so motion is checked against Simbody instead.
#include <random>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "support/cooperative_fixtures.hpp"
#include "support/mujoco_oracle.hpp"
#include "support/test_robots.hpp"

namespace coopdyn {
namespace {

TEST(VsMujoco, TwoPuma560AtRest) {
  test::CooperativeFixture f = test::twoPuma560HoldingBox(true, test::physicalPuma560());
  test::MujocoSystem mujoco(f.model, f.state);
  ASSERT_EQ(mujoco.model()->nv, f.model.nv() + 6);
  CooperativeData data(f.model);
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd tau = Eigen::VectorXd::NullaryExpr(f.model.nv(), [&] { return 5 * normal(rng); });
    closedChainForwardDynamics(f.model, data, f.state, tau);
    mujoco.setState(f.state, tau);
    const Eigen::VectorXd soft = mujoco.forwardJointAccelerations();
    const Eigen::VectorXd rigid = mujoco.rigidKktJointAccelerations();
    const double scale = std::max(1.0, data.ddq.norm());
    // Rigid solve from MuJoCo's matrices: the same equations, so rounding only.
    EXPECT_LT((rigid - data.ddq).norm(), 1e-9 * scale) << "rigid " << rigid.transpose() << "\ncoopdyn " << data.ddq.transpose();
    // Soft welds: the compliance of solimp 0.9999 leaves a relative error of order 1e-5.
    EXPECT_LT((soft - data.ddq).norm(), 1e-3 * scale) << "mj_forward " << soft.transpose();
    RecordProperty("soft_weld_relative_error", std::to_string((soft - data.ddq).norm() / scale));
  }
}

}  // namespace
}  // namespace coopdyn
