// Linked mobile robots (Deshpande & Luntz): the paper's numbers from the example files through the
// general model, the closed forms of eqs. 12–13, scale independence, equilibrium of the whole
// chain, the redundant family against a fine sweep, four robots, bad input.
#include <algorithm>
#include <cmath>

#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "coopdyn/common/error.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/scenario_file.hpp"
#include "coopdyn/io/scenario_run.hpp"
#include "coopdyn/mobility/linked_robots.hpp"

namespace coopdyn {
namespace {

const std::string kExamples = std::string(COOPDYN_SOURCE_DIR) + "/examples/";

MobileRobotBody body(const std::string& name, GroundContact contact, double scale = 1) {
  return {name, 4.0, 0.1 * scale, 0.03477 * scale, contact};
}
RobotLink link(double scale = 1) {
  return {Eigen::Vector2d(0.1, 0) * scale, Eigen::Vector2d(-0.1, 0.090023) * scale, 0.2000521 * scale};
}

TEST(MobileLift, TwoRobotsReproduceThePaper) {
  const io::MobileLiftScenario scenario = io::loadMobileLiftScenario(kExamples + "deshpande-luntz-two-robot-lift.yaml");
  const MobileLiftResult result = runMobileLift(scenario.task);
  ASSERT_EQ(result.redundancy, 0);
  EXPECT_NEAR(std::abs(result.demands[0].traction), 31.444, 5e-4);
  EXPECT_NEAR(std::abs(result.demands[1].traction), 31.444, 5e-4);
  EXPECT_NEAR(result.demands[0].friction_required, 1.344, 5e-4);
  EXPECT_NEAR(result.demands[1].friction_required, 0.571, 5e-4);
  ASSERT_TRUE(result.demands[0].tipping_fraction);
  EXPECT_NEAR(*result.demands[0].tipping_fraction, -0.210, 5e-4);
  EXPECT_FALSE(result.demands[1].tipping_fraction);  // B pivots on a corner
}

TEST(MobileLift, TwoRobotsEqualTheClosedFormsOfEquations12And13) {
  const LinkedRobotChain chain({body("A", GroundContact::kFull), body("B", GroundContact::kRearCorner)}, {link()});
  const auto d = contactDemands(chain, contactForceFamily(chain).particular);
  const double l = 0.1, m = 4, g = 9.81, t = chain.linkSlope(0);
  const double lever = 0.03477 + 0.090023;  // h + b_h: B's hinge above its pivot
  EXPECT_NEAR(std::abs(d[0].traction), m * g * l / lever, 1e-9);       // eq. 12
  EXPECT_NEAR(d[1].friction_required, l / (lever + l * t), 1e-9);      // eq. 13
  EXPECT_NEAR(d[0].friction_required, l / (lever - l * t), 1e-9);
  // A's hinge at (l, h) from its bottom centre: tp_A = −(x_a t − y_a) / (l (r − t)), r = lever / l.
  EXPECT_NEAR(*d[0].tipping_fraction, -(l * t - 0.03477) / (l * (lever / l - t)), 1e-9);
  EXPECT_NEAR(t, 0.5039, 1e-4);
}

TEST(MobileLift, DynamicLiftMatchesItsClosedForms) {
  // Both robots accelerate at a = α g (reference notes, Fig. 5), with ĥ = h / l and c = t − ĥ:
  // T_x/mg = (1 − α ĥ)/r, μ_A = (T − α)/(1 − t T), μ_B = (T + α)/(1 + t T), f_r = (T + α)/(T − α),
  // tp_A = −(c T + α ĥ)/(1 − t T), T = T_x/mg.
  const LinkedRobotChain chain({body("A", GroundContact::kFull), body("B", GroundContact::kRearCorner)}, {link()});
  const double r = (0.03477 + 0.090023) / 0.1, t = chain.linkSlope(0), h_hat = 0.3477, c = t - h_hat;
  for (double alpha : {0.05, 0.15, 0.3}) {
    const Eigen::VectorXd f = contactForceFamily(chain, alpha * 9.81).particular;
    const auto d = contactDemands(chain, f);
    const double T = (1 - alpha * h_hat) / r;
    EXPECT_NEAR(std::abs(d[1].traction) / (4 * 9.81) - alpha, T, 1e-9);  // B pulls the link and accelerates
    EXPECT_NEAR(d[0].friction_required, (T - alpha) / (1 - t * T), 1e-9);
    EXPECT_NEAR(d[1].friction_required, (T + alpha) / (1 + t * T), 1e-9);
    EXPECT_NEAR(std::abs(d[1].traction) / std::abs(d[0].traction), (T + alpha) / (T - alpha), 1e-9);
    EXPECT_NEAR(*d[0].tipping_fraction, -(c * T + alpha * h_hat) / (1 - t * T), 1e-9);
    EXPECT_NEAR(accelerationForTractionRatio(chain, (T + alpha) / (T - alpha)), alpha * 9.81, 1e-9);
  }
}

// A sweep of many lifts (each a friction optimisation) hears its progress and stops when told,
// keeping the rows so far: a run is interruptible in every kind, the lift's too.
TEST(MobileLift, ALongSweepStopsWhenItsProgressSaysSo) {
  io::MobileLiftScenario scenario = io::loadMobileLiftScenario(kExamples + "deshpande-luntz-two-robot-lift.yaml");
  scenario.task.acceleration_sweep = SweepRange{0, 0.3, 100000};
  std::vector<double> heard;
  const MobileLiftResult result = runMobileLift(scenario.task, [&](double fraction) {
    heard.push_back(fraction);
    return fraction < 1e-3;
  });
  EXPECT_FALSE(result.completed);
  EXPECT_EQ(heard, (std::vector<double>{63e-5, 127e-5}));
  ASSERT_EQ(result.acceleration_sweep.size(), 127u);  // the lifts before the second report
  EXPECT_NEAR(result.acceleration_sweep.back().acceleration_over_g, 0.3 * 126 / 99999, 1e-15);
  scenario.task.acceleration_sweep->steps = 200;
  const MobileLiftResult whole = runMobileLift(scenario.task, [](double) { return true; });
  EXPECT_TRUE(whole.completed);
  EXPECT_EQ(whole.acceleration_sweep.size(), 200u);
}

TEST(MobileLift, ADynamicLiftPastLiftOffNamesTheRobotAndTheAcceleration) {
  // From the closed forms above, B's normal force is m g (1 + t T) with T = (1 − α ĥ)/r: it
  // vanishes at α* = (r + t) / (t ĥ). A chain twice the size has the same ratios, so the same α*.
  const LinkedRobotChain chain({body("A", GroundContact::kFull, 2), body("B", GroundContact::kRearCorner, 2)}, {link(2)});
  const double r = (0.03477 + 0.090023) / 0.1, t = chain.linkSlope(0), h_hat = 0.3477;
  const double alpha_star = (r + t) / (t * h_hat);
  EXPECT_TRUE(dynamicLift(chain, 0.999 * alpha_star * 9.81).on_ground);
  const DynamicLift past = dynamicLift(chain, 1.001 * alpha_star * 9.81);
  EXPECT_FALSE(past.on_ground);
  EXPECT_EQ(past.leaving_robot, 1);
  EXPECT_LT(past.demands[1].normal, 0);
  EXPECT_NE(past.infeasibility.find("robot 'B' would leave the ground"), std::string::npos) << past.infeasibility;
  const LiftOff lift_off = liftOff(chain, 0, 1.5 * alpha_star * 9.81);
  EXPECT_NEAR(lift_off.acceleration, alpha_star * 9.81, 1e-7 * alpha_star * 9.81);
  EXPECT_EQ(lift_off.robot, 1);
  EXPECT_THROW(liftOff(chain, 1.5 * alpha_star * 9.81, 0), ContractError);
  // liftForces is the same lift for a family of any acceleration: its forces below α*, and past
  // it the same refusal, as an infeasibility (the physics forbids it, not the input).
  const double below = 0.9 * alpha_star * 9.81;
  EXPECT_EQ(liftForces(chain, contactForceFamily(chain, below)), dynamicLift(chain, below).forces);
  try {
    liftForces(chain, contactForceFamily(chain, 1.001 * alpha_star * 9.81));
    FAIL() << "a lift past lift-off gave forces";
  } catch (const InfeasibleError& error) {
    EXPECT_NE(std::string(error.what()).find("the chain cannot be lifted: robot 'B' would leave the ground"), std::string::npos)
        << error.what();
  }

  // A sweep across it keeps every row and marks those past it; a dynamic lift past it is
  // reported, not a crash or a table with a non-finite value.
  const std::string file = R"(name: lift-off
mobile_lift:
  robots:
    - {name: rear, mass: 6, half_length: 0.2, half_height: 0.06954, ground: full}
    - {name: front, mass: 6, half_length: 0.2, half_height: 0.06954, ground: rear_corner}
  links:
    - {rear_hinge: [0.2, 0], front_hinge: [-0.2, 0.180046], length: 0.4001042}
  acceleration_sweep: {from: 9, to: 11, steps: 5}
  dynamic_lift: {acceleration_over_g: 10.5}
)";
  const io::ScenarioRun run = io::runScenario(io::loadScenarioFileFromString(file, "lift-off.yaml", "."));
  ASSERT_FALSE(run.failed()) << run.failure();
  ASSERT_EQ(run.tables().size(), 1u);
  const io::ResultTable& sweep = run.tables()[0];
  ASSERT_EQ(sweep.numRows(), 5);
  const auto on_ground = std::find(sweep.columns.begin(), sweep.columns.end(), "on_ground") - sweep.columns.begin();
  ASSERT_LT(on_ground, sweep.numColumns());
  for (int row = 0; row < 5; ++row) {
    const double alpha = 9 + 0.5 * row;
    EXPECT_EQ(sweep.values[static_cast<std::size_t>(row * sweep.numColumns() + on_ground)], alpha < alpha_star ? 1 : 0) << alpha;
  }
  const nlohmann::json summary = nlohmann::json::parse(run.summaryJson({}));
  EXPECT_EQ(summary["acceleration_sweep"]["lift_off"]["robot"], "front");
  EXPECT_NEAR(summary["acceleration_sweep"]["lift_off"]["acceleration_over_g"].get<double>(), alpha_star, 1e-6);
  EXPECT_EQ(summary["dynamic_lift"]["on_ground"], false);
  EXPECT_EQ(summary["dynamic_lift"]["lift_off"]["robot"], "front");
  EXPECT_TRUE(summary["dynamic_lift"]["friction_required"][1].is_null());
  ASSERT_EQ(run.warnings().size(), 2u);
  EXPECT_NE(run.warnings()[0].find("dynamic_lift: not possible at a/g = 10.5: robot 'front' would leave the ground (its normal force"), std::string::npos)
      << run.warnings()[0];
  EXPECT_NE(run.warnings()[1].find("3 of its 5 samples"), std::string::npos) << run.warnings()[1];

  // Braking hard lifts the rear robot instead (N_A = m g (1 − t T) vanishes at α = (1 − r/t)/ĥ,
  // about −4.25): a sweep that starts off the ground, comes onto it and leaves it again counts
  // its samples on the ground and names the lift-off where it leaves, at α*.
  std::string braking = file;
  braking.replace(braking.find("{from: 9, to: 11, steps: 5}"), 27, "{from: -6, to: 11, steps: 18}");
  const io::ScenarioRun both_ways = io::runScenario(io::loadScenarioFileFromString(braking, "braking.yaml", "."));
  const nlohmann::json sweep_summary = nlohmann::json::parse(both_ways.summaryJson({}))["acceleration_sweep"];
  EXPECT_EQ(sweep_summary["samples_on_ground"], 14);  // −4 … 9
  EXPECT_EQ(sweep_summary["lift_off"]["robot"], "front");
  EXPECT_NEAR(sweep_summary["lift_off"]["acceleration_over_g"].get<double>(), alpha_star, 1e-6);
  // One that starts off the ground and never leaves it again has no lift-off to locate; its
  // warning still names the robot that is off the ground.
  std::string braking_only = file;
  braking_only.replace(braking_only.find("{from: 9, to: 11, steps: 5}"), 27, "{from: -6, to: 5, steps: 12}");
  braking_only.replace(braking_only.find("  dynamic_lift: {acceleration_over_g: 10.5}\n"), 44, "");
  const io::ScenarioRun braking_run = io::runScenario(io::loadScenarioFileFromString(braking_only, "braking_only.yaml", "."));
  ASSERT_EQ(braking_run.warnings().size(), 1u);
  EXPECT_NE(braking_run.warnings()[0].find("at a/g = -6, the first such sample, robot 'rear' leaves the ground"), std::string::npos)
      << braking_run.warnings()[0];
}

TEST(MobileLift, StaticResultsDoNotDependOnTheLengthScale) {
  const LinkedRobotChain small({body("A", GroundContact::kFull), body("B", GroundContact::kRearCorner)}, {link()});
  const LinkedRobotChain large({body("A", GroundContact::kFull, 7.3), body("B", GroundContact::kRearCorner, 7.3)},
                               {link(7.3)});
  const auto a = contactDemands(small, contactForceFamily(small).particular);
  const auto b = contactDemands(large, contactForceFamily(large).particular);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(a[i].traction, b[i].traction, 1e-9);
    EXPECT_NEAR(a[i].friction_required, b[i].friction_required, 1e-12);
  }
  EXPECT_NEAR(*a[0].tipping_fraction, *b[0].tipping_fraction, 1e-12);
}

TEST(MobileLift, TheGroundForcesBalanceTheChainAsAWhole) {
  // Independent of the articulated-object model: Σ F_y = Σ m g, Σ F_x = Σ m a, for every member.
  const LinkedRobotChain chain(
      {body("A", GroundContact::kFull), body("B", GroundContact::kFull), body("C", GroundContact::kRearCorner)},
      {link(), link()});
  for (double a : {0.0, 0.7, 2.0}) {
    const ContactForceFamily family = contactForceFamily(chain, a);
    ASSERT_EQ(family.null_space.cols(), 1);
    for (double y : {-20.0, 0.0, 13.0}) {
      const Eigen::VectorXd f = family.particular + family.null_space * y;
      double fx = 0, fy = 0;
      for (int i = 0; i < 3; ++i) {
        fx += f[chain.contactOffset(i)];
        fy += f[chain.contactOffset(i) + 1];
      }
      EXPECT_NEAR(fy, 3 * 4 * 9.81, 1e-9);
      EXPECT_NEAR(fx, 3 * 4 * a, 1e-9);
    }
  }
}

TEST(MobileLift, ThreeRobotsReproduceThePaperAndTheOptimumBeatsAFineSweep) {
  const io::MobileLiftScenario scenario =
      io::loadMobileLiftScenario(kExamples + "deshpande-luntz-three-robot-lift.yaml");
  const MobileLiftResult result = runMobileLift(scenario.task);
  const LinkedRobotChain& chain = scenario.task.chain;
  ASSERT_EQ(result.redundancy, 1);
  ASSERT_TRUE(result.equal_friction_share);
  EXPECT_NEAR(*result.equal_friction_share, 0.5, 5e-4);
  EXPECT_NEAR(*result.equal_friction_mu, 0.502, 5e-4);
  ASSERT_EQ(result.tipping_limits.size(), 1u);
  EXPECT_EQ(chain.robot(result.tipping_limits[0].first).name, "B");
  EXPECT_NEAR(result.tipping_limits[0].second, 0.471, 5e-4);
  EXPECT_NEAR(result.demands[2].friction_required, 0.571, 5e-4);  // C as B in the two-robot case
  // The closed forms of the family (reference notes): μ_A(f) = f / (r − f t), μ_B(f) = (1 − f) / (r − (1 − f) t).
  const double r = (0.03477 + 0.090023) / 0.1, t = chain.linkSlope(0);
  const ContactForceFamily family = contactForceFamily(chain);
  for (const ShareSample& s : shareSweep(chain, family, 0.05, 0.95, 19)) {
    EXPECT_NEAR(s.demands[0].friction_required, s.share / (r - s.share * t), 1e-9);
    EXPECT_NEAR(s.demands[1].friction_required, (1 - s.share) / (r - (1 - s.share) * t), 1e-9);
  }
  // The optimiser against a sweep of 20001 shares: min over tipping-feasible shares of max(μ_A, μ_B).
  double best = 1e9, best_share = -1;
  for (const ShareSample& s : shareSweep(chain, family, 0, 1, 20001)) {
    bool ok = true;
    for (const auto& d : s.demands) ok = ok && d.normal_positive() && d.tipping_holds();
    const double worst = std::max(s.demands[0].friction_required, s.demands[1].friction_required);
    if (ok && worst < best) {
      best = worst;
      best_share = s.share;
    }
  }
  ASSERT_TRUE(result.optimum.feasible);
  EXPECT_LE(result.optimum.max_friction, best + 1e-9);
  EXPECT_NEAR(result.optimum.max_friction, best, 1e-4);
  EXPECT_NEAR(tractionShares(chain, result.optimum.forces)[0], best_share, 1e-4);
  EXPECT_NEAR(best_share, 0.471, 1e-3);
}

TEST(MobileLift, FourRobotsHaveTwoFreeSharesAndTheOptimumBeatsAGrid) {
  const LinkedRobotChain chain({body("A", GroundContact::kFull), body("B", GroundContact::kFull),
                                body("C", GroundContact::kFull), body("D", GroundContact::kRearCorner)},
                               {link(), link(), link()});
  const ContactForceFamily family = contactForceFamily(chain);
  ASSERT_EQ(family.null_space.cols(), 2);
  const FrictionOptimum optimum = minimiseFrictionRequirement(chain, family);
  ASSERT_TRUE(optimum.feasible);
  double best = 1e9;
  constexpr int kGrid = 300;
  for (int a = 0; a <= kGrid; ++a) {
    for (int b = 0; a + b <= kGrid; ++b) {
      Eigen::Vector3d shares(a, b, kGrid - a - b);
      const Eigen::VectorXd f = forcesForShares(chain, family, shares / kGrid);
      const auto d = contactDemands(chain, f);
      bool ok = true;
      double worst = 0;
      for (int i = 0; i < 3; ++i) {
        ok = ok && d[static_cast<std::size_t>(i)].normal_positive() && d[static_cast<std::size_t>(i)].tipping_holds();
        worst = std::max(worst, d[static_cast<std::size_t>(i)].friction_required);
      }
      if (ok) best = std::min(best, worst);
    }
  }
  EXPECT_LE(optimum.max_friction, best + 1e-9);
  EXPECT_GT(optimum.max_friction, best - 0.01);
  for (const auto& d : contactDemands(chain, optimum.forces)) EXPECT_TRUE(d.tipping_holds());
}

// A robot a million times heavier than the others: its ground forces dwarf the traction, and the
// shares are still found (rounding is judged against the forces, not the traction). Past 10⁶ kg a
// robot is refused at its field, as an object is (a fuzzer's case: 4.8e48 kg).
TEST(MobileLift, AHeavyRobotIsWithinRangeOrRefusedByName) {
  std::string text = R"(mobile_lift:
  robots:
    - {name: A, mass: 4, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: B, mass: MASS, half_length: 0.1, half_height: 0.03477, ground: full}
    - {name: C, mass: 4, half_length: 0.1, half_height: 0.03477, ground: rear_corner}
  links:
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}
    - {rear_hinge: [0.1, 0], front_hinge: [-0.1, 0.090023], length: 0.2000521}
  share_sweep: {from: 0, to: 1, steps: 11}
)";
  const auto with = [&](const std::string& mass) {
    std::string t = text;
    t.replace(t.find("MASS"), 4, mass);
    return t;
  };
  const io::ScenarioRun run = io::runScenario(io::loadScenarioFileFromString(with("1e6"), "heavy.yaml", "."));
  EXPECT_TRUE(run.completed());
  // The library takes heavier robots than the loader: 10⁹ kg, its forces 10⁸ times the traction.
  MobileRobotBody heavy = body("B", GroundContact::kFull);
  heavy.mass = 1e9;
  RobotLink long_link = link();
  long_link.length = 5.2000520;
  const LinkedRobotChain chain({body("A", GroundContact::kFull), heavy, body("C", GroundContact::kRearCorner)}, {link(), long_link});
  const ContactForceFamily family = contactForceFamily(chain);
  const double share = equalFrictionShare(chain, family);
  EXPECT_TRUE(share >= 0 && share <= 1) << share;
  try {
    io::loadScenarioFileFromString(with("4.8e48"), "heavier.yaml", ".");
    FAIL() << "a robot of 4.8e48 kg was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mobile_lift.robots[1].mass"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4.8e+48 kg"), std::string::npos) << e.what();
  }
  // The same for every magnitude a unit slip would make: a gravity of 1e300, a robot 1e300 m long.
  for (const auto& [from, to, field] : {std::tuple<std::string, std::string, std::string>{"mobile_lift:\n", "mobile_lift:\n  gravity: 1e300\n", "mobile_lift.gravity"},
                                        {"half_length: 0.1, half_height: 0.03477, ground: full}", "half_length: 1e300, half_height: 0.03477, ground: full}", "mobile_lift.robots[0].half_length"}}) {
    std::string t = with("4");
    t.replace(t.find(from), from.size(), to);
    try {
      io::loadScenarioFileFromString(t, "slip.yaml", ".");
      ADD_FAILURE() << "accepted " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("1e+300"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("check the units"), std::string::npos) << e.what();
    }
  }
}

TEST(MobileLift, BadChainsAreRefusedWithTheReason) {
  const auto two = [](RobotLink l, double mass = 4) {
    MobileRobotBody b = body("B", GroundContact::kRearCorner);
    b.mass = mass;
    return LinkedRobotChain({body("A", GroundContact::kFull), b}, {l});
  };
  RobotLink short_link = link();
  short_link.length = 0.05;  // shorter than the 0.09 m between the hinges' heights
  try {
    two(short_link);
    FAIL() << "a link too short was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not meet"), std::string::npos) << e.what();
  }
  EXPECT_THROW(two(link(), 0.0), InputError);
  // B's hinge on its pivot corner: the link's pull has no moment about it.
  RobotLink at_pivot = link();
  at_pivot.front_hinge = Eigen::Vector2d(-0.1, -0.03477);
  at_pivot.length = 0.2;
  try {
    contactForceFamily(two(at_pivot));
    FAIL() << "a chain that cannot be lifted was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be lifted"), std::string::npos) << e.what();
  }
  // A steep, short link from A's bottom corner lifts A itself: its normal force turns negative.
  const LinkedRobotChain steep = two({Eigen::Vector2d(0.1, -0.03477), Eigen::Vector2d(-0.1, 0), 0.05});
  const auto d = contactDemands(steep, contactForceFamily(steep).particular);
  EXPECT_LT(d[0].normal, 0);
  EXPECT_TRUE(std::isinf(d[0].friction_required));
}

}  // namespace
}  // namespace coopdyn
