// Load distribution (Zhao, Ren & Huang 2000): the paper's example from the example file, the
// closed form against the general solvers, optimality, power balance, limits and cones.
#include <random>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/io/scenario.hpp"
#include "support/cooperative_fixtures.hpp"
#include "support/test_robots.hpp"
#include "support/ipopt_qp.hpp"

namespace coopdyn {
namespace {

const std::string kZhaoExample = std::string(COOPDYN_SOURCE_DIR) + "/examples/zhao2000-two-puma262-disk.yaml";

struct ZhaoSystem {
  io::Scenario scenario = io::loadScenario(kZhaoExample);
  CooperativeData cdata{scenario.model()};
  LoadDistributionData ddata{scenario.model()};
  ClosedChainMotion motion{scenario.model()};

  ZhaoSystem() { motion.state = scenario.task.initial_state; }
  const CooperativeModel& model() const { return scenario.model(); }
  void at(double t) {
    closedChainMotionAt(scenario.task, t, cdata, motion);
    updateDynamicLoads(model(), cdata, ddata, motion);
  }
};

// A cooperative system held still at its fixture state, its dynamic loads computed.
struct HeldSystem {
  CooperativeModel model;
  CooperativeData cdata{model};
  LoadDistributionData ddata{model};
  ClosedChainMotion motion{model};
  HeldSystem(CooperativeModel m, const CooperativeState& state) : model(std::move(m)) {
    motion.state = state;
    completeMotionFromObject(model, cdata, motion);
    updateDynamicLoads(model, cdata, ddata, motion);
  }
};

// The torque family's directions T = Aᵀ Z (Z spans null W).
Eigen::MatrixXd familyDirections(const CooperativeData& cdata) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(cdata.W, Eigen::ComputeFullV);
  return cdata.A.transpose() * svd.matrixV().rightCols(cdata.W.cols() - svd.rank());
}

TEST(ZhaoExample, TheLayoutReproducesThePapersPoses) {
  ZhaoSystem s;
  EXPECT_NEAR(s.model().object().mass, 0.254469, 1e-6);
  s.at(0);
  EXPECT_LT((s.motion.state.X_WO.translation() - Eigen::Vector3d(0, 0, 0.5472)).norm(), 1e-9);
  s.at(10);
  // The end configuration of arm 1 puts the disk at (100, −100, 350) mm, orientation unchanged.
  EXPECT_LT((s.motion.state.X_WO.translation() - Eigen::Vector3d(0.1, -0.1, 0.35)).norm(), 1e-9);
  EXPECT_LT(orientationError<double>(s.motion.state.X_WO.rotation(), Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_LT(maxClosureError(s.model(), s.cdata).first, 1e-9);
}

TEST(ZhaoExample, JointMotionMatchesFiniteDifferences) {
  ZhaoSystem s;
  const double t = 3.7, h = 1e-4;
  s.at(t - h);
  const Eigen::VectorXd q_minus = s.motion.state.q, v_minus = s.motion.state.v;
  s.at(t + h);
  const Eigen::VectorXd q_plus = s.motion.state.q, v_plus = s.motion.state.v;
  s.at(t);
  EXPECT_LT((s.motion.state.v - (q_plus - q_minus) / (2 * h)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((s.motion.ddq - (v_plus - v_minus) / (2 * h)).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(ZhaoExample, OneArmHoldingTheDiskStillNeedsTheLeverArmTorques) {
  // 2.496 N at lever arms 0.293, 0.293 and 0.090 m (reference notes): |τ| = 0.731, 0.731, 0.225.
  ZhaoSystem s;
  s.at(0);
  carryAlone(s.model(), s.cdata, s.ddata, 0);
  const double weight = s.model().object().mass * 9.81;
  const Eigen::VectorXd tau = s.ddata.tau.head(6).cwiseAbs();
  EXPECT_NEAR(tau[1], weight * 0.293, 1e-9);
  EXPECT_NEAR(tau[2], weight * 0.293, 1e-9);
  EXPECT_NEAR(tau[4], weight * 0.090, 1e-9);
  EXPECT_LT(tau[0] + tau[3] + tau[5], 1e-12);
  EXPECT_LT(s.ddata.tau.tail(6).norm(), 1e-15);  // massless arm 2 carries nothing
}

TEST(ZhaoExample, ClosedFormEqualsTheGeneralAndStarSolvers) {
  ZhaoSystem s;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> positive(0.2, 3.0);
  for (double t : {0.0, 1.3, 5.0, 8.8}) {
    s.at(t);
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd w = trial == 0 ? Eigen::VectorXd::Ones(12)
                                           : Eigen::VectorXd(Eigen::VectorXd::NullaryExpr(12, [&] { return positive(rng); }));
      distributeLoadClosedForm(s.model(), s.cdata, s.ddata, w, 0);
      const Eigen::VectorXd closed = s.ddata.tau;
      distributeLoad(s.model(), s.cdata, s.ddata, w);
      const Eigen::VectorXd star = s.ddata.tau;
      distributeLoadLexicographic(s.model(), s.cdata, s.ddata, w);
      const double scale = closed.norm();
      EXPECT_LT((star - closed).norm(), 1e-9 * scale) << "t = " << t;
      EXPECT_LT((s.ddata.tau - closed).norm(), 1e-9 * scale) << "t = " << t;
      // With arm 2's joints as q the closed form gives the same optimum.
      distributeLoadClosedForm(s.model(), s.cdata, s.ddata, w, 1);
      EXPECT_LT((s.ddata.tau - closed).norm(), 1e-9 * scale) << "t = " << t;
    }
  }
}

TEST(ZhaoExample, ClosedFormIsSingularAtRestUnderThePowerCriterionAndTheLexicographicSolverIsNot) {
  ZhaoSystem s;
  s.at(0);
  const Eigen::VectorXd w = minimumPowerWeights(s.motion.state.v);
  EXPECT_EQ(w.norm(), 0.0);
  EXPECT_THROW(distributeLoadClosedForm(s.model(), s.cdata, s.ddata, w), NumericalError);
  distributeLoadLexicographic(s.model(), s.cdata, s.ddata, w);
  const Eigen::VectorXd lexicographic = s.ddata.tau;
  distributeLoad(s.model(), s.cdata, s.ddata, Eigen::VectorXd::Ones(12));
  EXPECT_LT((lexicographic - s.ddata.tau).norm(), 1e-9 * s.ddata.tau.norm());  // at rest: the minimum torque
}

TEST(ZhaoExample, EachCriterionIsAnOptimumAndBeatsTheOtherOnItsOwnMeasure) {
  ZhaoSystem s;
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(12);
  int exact_power_optima = 0;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k;
    s.at(t);
    const Eigen::VectorXd& v = s.motion.state.v;
    distributeLoadLexicographic(s.model(), s.cdata, s.ddata, unit);
    const Eigen::VectorXd tau_t = s.ddata.tau;
    const Eigen::VectorXd w = minimumPowerWeights(v);
    const LexicographicInfo info = distributeLoadLexicographic(s.model(), s.cdata, s.ddata, w);
    const Eigen::VectorXd tau_p = s.ddata.tau;
    EXPECT_LE(tau_t.squaredNorm(), tau_p.squaredNorm() * (1 + 1e-12)) << "t = " << t;
    EXPECT_LE(v.cwiseProduct(tau_p).squaredNorm(), v.cwiseProduct(tau_t).squaredNorm() * (1 + 1e-12) + 1e-300)
        << "t = " << t;
    // Optimality: the gradient is orthogonal to every feasible direction, and random feasible
    // perturbations do not improve the criterion.
    const Eigen::MatrixXd T = familyDirections(s.cdata);
    EXPECT_LT((T.transpose() * tau_t).norm(), 1e-10 * tau_t.norm()) << "t = " << t;
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd step = T * Eigen::VectorXd::NullaryExpr(T.cols(), [&] { return normal(rng); }) * 1e-3;
      EXPECT_GE((tau_t + step).squaredNorm(), tau_t.squaredNorm());
      if (info.left_to_level_two == 0) {
        EXPECT_GE(w.cwiseProduct(tau_p + step).squaredNorm(), w.cwiseProduct(tau_p).squaredNorm() * (1 - 1e-12));
      }
    }
    if (info.left_to_level_two == 0 && w.norm() > 0) {
      const Eigen::VectorXd w2 = w.cwiseAbs2();
      EXPECT_LT((T.transpose() * w2.cwiseProduct(tau_p)).norm(), 1e-9 * w.cwiseProduct(tau_p).norm() + 1e-15);
      ++exact_power_optima;
    }
  }
  EXPECT_GT(exact_power_optima, 50);
}

TEST(ZhaoExample, NetInputPowerIsThePowerDeliveredToTheDiskUnderEveryCriterion) {
  ZhaoSystem s;
  for (double t : {0.5, 2.0, 5.0, 9.5}) {
    s.at(t);
    const Eigen::Matrix<double, 6, 1> P = s.model().fromObjectComponents(s.ddata.P);
    const double object_power = s.motion.state.V_WC.toVector().dot(P);
    const Eigen::VectorXd& v = s.motion.state.v;
    carryAlone(s.model(), s.cdata, s.ddata, 0);
    EXPECT_NEAR(v.dot(s.ddata.tau), object_power, 1e-12);
    distributeLoadLexicographic(s.model(), s.cdata, s.ddata, Eigen::VectorXd::Ones(12));
    EXPECT_NEAR(v.dot(s.ddata.tau), object_power, 1e-12);
    distributeLoadLexicographic(s.model(), s.cdata, s.ddata, minimumPowerWeights(v));
    EXPECT_NEAR(v.dot(s.ddata.tau), object_power, 1e-12);
  }
}

TEST(ZhaoExample, CooperationCutsThePeakTorquesOfTheLoadedJoints) {
  const io::Scenario scenario = io::loadScenario(kZhaoExample);
  const LoadDistributionRun run = runLoadDistribution(scenario.task, scenario.distribution);
  using C = DistributionCriterion;
  auto peaks = [&](C criterion) {
    Eigen::VectorXd peak = Eigen::VectorXd::Zero(12);
    for (const auto& tau : run.find(criterion)->tau) peak = peak.cwiseMax(tau.cwiseAbs());
    EXPECT_EQ(peak, run.find(criterion)->peak_torque) << criterionName(criterion);
    return peak;
  };
  const Eigen::VectorXd single = peaks(C::kSingleRobot), torque = peaks(C::kMinimumTorque),
                        power = peaks(C::kMinimumPower);
  // Joints 2, 3 and 5 of arm 1 carry the disk's weight. Sharing at least halves the peaks of the
  // shoulder and elbow; the wrist pitch (joint 5, 90 mm from the disk's centre) keeps 78 % of its
  // peak under the minimum-torque criterion and 73 % under the power criterion.
  for (int j : {1, 2}) EXPECT_LT(torque[j], 0.5 * single[j]) << "joint " << j + 1;
  EXPECT_LT(power[1], 0.5 * single[1]);
  EXPECT_LT(power[2], 0.65 * single[2]);
  EXPECT_LT(torque[4], 0.8 * single[4]);
  EXPECT_LT(power[4], 0.8 * single[4]);
  // Joints 1, 4 and 6: the weight's line of action passes (nearly) through their axes, so one arm
  // alone needs almost nothing there; sharing adds internal loads of a few hundredths of N m.
  for (int j : {0, 3, 5}) {
    EXPECT_LT(single[j], 0.06) << "joint " << j + 1;
    EXPECT_LT(torque[j], 0.06) << "joint " << j + 1;
  }
  // Net input energy equal under every criterion, and equal to the disk's.
  const double single_energy = run.find(C::kSingleRobot)->energies.net_input;
  EXPECT_NEAR(run.find(C::kMinimumTorque)->energies.net_input, single_energy, 1e-9);
  EXPECT_NEAR(run.find(C::kMinimumPower)->energies.net_input, single_energy, 1e-9);
  // The power criterion spreads power more evenly over the joints.
  EXPECT_LT(run.find(C::kMinimumPower)->energies.joint_power_norm, run.find(C::kMinimumTorque)->energies.joint_power_norm);
}

// Limits on two planar 3R arms holding a bar: the optimum with one torque limit active is known
// in closed form, τ = τ* + T y with y the least ‖τ‖ change that moves τ_j to the limit.
TEST(LimitedDistribution, ATorqueLimitIsMetExactlyAtTheHandComputedOptimum) {
  test::CooperativeFixture f = test::twoPlanarArmsHoldingBar();
  HeldSystem held(f.model, f.state);
  CooperativeData& cdata = held.cdata;
  LoadDistributionData& ddata = held.ddata;
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(f.model.nv());
  distributeLoad(f.model, cdata, ddata, unit);
  const Eigen::VectorXd tau_star = ddata.tau;
  int j = 0;
  tau_star.cwiseAbs().maxCoeff(&j);
  const double limit = 0.8 * std::abs(tau_star[j]);
  // The model with that limit.
  std::vector<CooperatingRobot> robots;
  std::vector<Grasp> grasps;
  for (int i = 0; i < f.model.numRobots(); ++i) {
    robots.push_back(f.model.robot(i));
    grasps.push_back(f.model.grasp(i));
  }
  const int robot = j < f.model.jointOffset(1) ? 0 : 1;
  const int local = j - f.model.jointOffset(robot);
  auto& arm = robots[static_cast<std::size_t>(robot)].model;
  Eigen::VectorXd effort = arm.effortLimits();
  effort[local] = limit;
  arm = arm.withEffortLimits(effort);
  const CooperativeModel limited_model(robots, f.model.object(), grasps, f.model.gravity(), f.model.planar());
  LimitedLoadDistribution limited(limited_model);
  const LimitedDistributionResult result = limited.distribute(limited_model, cdata, ddata, unit, false);
  ASSERT_TRUE(result.feasible) << result.infeasibility;
  EXPECT_NEAR(std::abs(ddata.tau[j]), limit, 1e-9);
  // Hand: min ‖τ* + T y‖² s.t. (τ* + T y)_j = ±limit, with Tᵀ τ* = 0: y = δ (TᵀT)⁻¹ t_j / (t_jᵀ (TᵀT)⁻¹ t_j).
  const Eigen::MatrixXd T = familyDirections(cdata);
  const Eigen::VectorXd t_j = T.row(j).transpose();
  const Eigen::VectorXd G_t = (T.transpose() * T).ldlt().solve(t_j);
  const double delta = std::copysign(limit, tau_star[j]) - tau_star[j];
  const Eigen::VectorXd expected = tau_star + T * (delta / t_j.dot(G_t) * G_t);
  EXPECT_LT((ddata.tau - expected).norm(), 1e-9 * expected.norm());
}

TEST(LimitedDistribution, FrictionConesSqueezeThePointContactsAndMatchIpopt) {
  constexpr double kMu = 0.15;
  test::CooperativeFixture f =
      test::ringOfPuma560(4, test::physicalPuma560(), ContactType::kPointWithFriction, kMu);
  HeldSystem held(f.model, f.state);
  CooperativeData& cdata = held.cdata;
  LoadDistributionData& ddata = held.ddata;
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(f.model.nv());
  LoadLimitOptions options;
  options.torque_limits = false;
  options.friction_facets = 16;
  LimitedLoadDistribution limited(f.model, options);
  const LimitedDistributionResult result = limited.distribute(f.model, cdata, ddata, unit, false);
  ASSERT_TRUE(result.feasible) << result.infeasibility;
  const double mu_inner = kMu * std::cos(M_PI / 16);
  double tightest = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d f_G = ddata.F.segment<3>(f.model.contactOffset(i));
    ASSERT_GT(f_G.z(), 0);
    const double needed = f_G.head<2>().norm() / f_G.z();
    EXPECT_LE(needed, kMu + 1e-9);  // inside the true cone
    tightest = std::max(tightest, needed);
  }
  EXPECT_GT(tightest, mu_inner - 1e-9);  // a facet is active: the squeeze is the least that holds
  EXPECT_LT((cdata.W * ddata.F - ddata.P).norm(), 1e-9);
  // The same QP by Ipopt.
  const Eigen::MatrixXd AQ = cdata.A;
  const Eigen::MatrixXd H = AQ * AQ.transpose();
  const Eigen::VectorXd g = AQ * ddata.D;
  Eigen::MatrixXd C(4 * 17, 12);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(4 * 17);
  C.setZero();
  for (int i = 0, row = 0; i < 4; ++i) {
    for (int k = 0; k < 16; ++k, ++row) {
      C(row, 3 * i) = -std::cos(2 * M_PI * k / 16);
      C(row, 3 * i + 1) = -std::sin(2 * M_PI * k / 16);
      C(row, 3 * i + 2) = mu_inner;
    }
    C(64 + i, 3 * i + 2) = 1;
  }
  const test::IpoptQpResult oracle = test::solveQpWithIpopt(H, g, cdata.W, ddata.P, C.topRows(68), c.head(68));
  ASSERT_TRUE(oracle.solved);
  EXPECT_LT((oracle.x - ddata.F).norm(), 1e-6 * ddata.F.norm());
  // Without the cones the minimum-torque wrenches slip.
  distributeLoad(f.model, cdata, ddata, unit);
  double slip = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d f_G = ddata.F.segment<3>(f.model.contactOffset(i));
    slip = std::max(slip, f_G.z() > 0 ? f_G.head<2>().norm() / f_G.z() : 1e9);
  }
  EXPECT_GT(slip, kMu);
}

TEST(LimitedDistribution, ImpossibleTorqueLimitsAreNamedWithTheShortfall) {
  test::CooperativeFixture f = test::twoPlanarArmsHoldingBar();
  std::vector<CooperatingRobot> robots;
  std::vector<Grasp> grasps;
  for (int i = 0; i < f.model.numRobots(); ++i) {
    robots.push_back(f.model.robot(i));
    // 0.01 N m: far too weak to hold 2.5 kg.
    robots.back().model = robots.back().model.withEffortLimits(Eigen::VectorXd::Constant(3, 0.01));
    grasps.push_back(f.model.grasp(i));
  }
  const CooperativeModel model(robots, f.model.object(), grasps, f.model.gravity(), f.model.planar());
  HeldSystem held(model, f.state);
  CooperativeData& cdata = held.cdata;
  LoadDistributionData& ddata = held.ddata;
  LimitedLoadDistribution limited(model);
  const LimitedDistributionResult result = limited.distribute(model, cdata, ddata, Eigen::VectorXd::Ones(6), false);
  EXPECT_FALSE(result.feasible);
  EXPECT_GT(result.violation, 0);
  EXPECT_NE(result.infeasibility.find("torque limit"), std::string::npos) << result.infeasibility;
  EXPECT_NE(result.infeasibility.find("short by"), std::string::npos) << result.infeasibility;
}

TEST(LoadDistribution, PassiveJointsCarryNoTorque) {
  test::CooperativeFixture f = test::twoPlanarArmsHoldingBar(true, ContactType::kRigid, {2});
  HeldSystem held(f.model, f.state);
  CooperativeData& cdata = held.cdata;
  LoadDistributionData& ddata = held.ddata;
  const LexicographicInfo info = distributeLoadLexicographic(f.model, cdata, ddata, Eigen::VectorXd::Ones(6));
  EXPECT_EQ(ddata.tau[2], 0.0);
  EXPECT_LT(info.equality_residual, 1e-9);
  EXPECT_EQ(info.family_dimension, 3 - 1);
  EXPECT_THROW(distributeLoad(f.model, cdata, ddata, Eigen::VectorXd::Ones(6)), ContractError);
}

}  // namespace
}  // namespace coopdyn
