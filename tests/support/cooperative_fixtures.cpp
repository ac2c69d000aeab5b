#include "support/cooperative_fixtures.hpp"

#include <stdexcept>

#include <Eigen/SVD>

namespace coopdyn::test {

namespace {

// Joint angles of robot i that put its end-effector on its grasp, from the first seed that works.
Eigen::VectorXd solveGrasp(const CooperatingRobot& robot, const Transform& X_WG, const std::vector<Eigen::VectorXd>& seeds) {
  RobotData data(robot.model);
  const Transform X_BG = robot.X_WB.inverse() * X_WG;
  for (const auto& seed : seeds) {
    const auto result = inverseKinematics(robot.model, data, robot.end_effector, X_BG, seed);
    if (result.converged) return result.q;
  }
  throw std::runtime_error("fixture: robot '" + robot.name + "' cannot reach its grasp");
}

CooperativeState closedState(const CooperativeModel& model, const Transform& X_WO,
                             const std::vector<std::vector<Eigen::VectorXd>>& seeds) {
  CooperativeState state;
  state.q = Eigen::VectorXd::Zero(model.nv());
  state.v = Eigen::VectorXd::Zero(model.nv());
  state.X_WO = X_WO;
  state.V_WC = Motion::Zero();
  for (int i = 0; i < model.numRobots(); ++i) {
    state.q.segment(model.jointOffset(i), model.robot(i).model.nv()) =
        solveGrasp(model.robot(i), X_WO * model.grasp(i).X_OG, seeds[static_cast<std::size_t>(i)]);
  }
  return state;
}

Eigen::VectorXd deg(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  int i = 0;
  for (double v : values) q[i++] = v * M_PI / 180;
  return q;
}

}  // namespace

CooperativeFixture twoPlanarArmsHoldingBar(bool gravity, ContactType contact, std::vector<int> passive_joints_of_first) {
  const RobotModel arm = planar3r();
  std::vector<CooperatingRobot> robots = {
      {"left", arm.withPassiveJoints(passive_joints_of_first), Transform::Identity(), arm.toolFrame()},
      {"right", arm, Transform::Translation({0.4, 0, 0}), arm.toolFrame()}};
  RigidObject bar;
  bar.name = "bar";
  bar.mass = 2.5;
  bar.inertia_C = Eigen::Vector3d(0.0001, 0.0022, 0.0022).asDiagonal();
  std::vector<Grasp> grasps = {{Transform::Translation({-0.05, 0, 0}), contact, 0.8},
                               {Transform(rotationZ(M_PI), Eigen::Vector3d(0.05, 0, 0)), contact, 0.8}};
  CooperativeModel model(robots, bar, grasps, gravity ? Eigen::Vector3d(0, -9.8, 0) : Eigen::Vector3d::Zero(), true);
  const Transform X_WO = Transform::Translation({0.2, 0.3, 0});
  CooperativeState state = closedState(model, X_WO, {{deg({141.4, -82.76, -58.64})}, {deg({38.6, 82.76, 58.64})}});
  return {model, state};
}

CooperativeFixture twoPuma560HoldingBox(bool gravity, const RobotModel& puma) {
  const int flange = puma.frameIndex("dh6");
  std::vector<CooperatingRobot> robots = {
      {"left", puma, Transform(rotationZ(M_PI / 2), Eigen::Vector3d(0, -0.5, 0)), flange},
      {"right", puma, Transform(rotationZ(-M_PI / 2), Eigen::Vector3d(0, 0.5, 0)), flange}};
  RigidObject box = solidBox(Eigen::Vector3d(0.4, 0.2, 0.1), 2.0 / (0.4 * 0.2 * 0.1));
  box.name = "box";
  // Flange z axes point into the box: +y on the left face, −y on the right one.
  std::vector<Grasp> grasps = {{Transform(rotationX(-M_PI / 2), Eigen::Vector3d(0, -0.1, 0)), ContactType::kRigid, 0.5},
                               {Transform(rotationX(M_PI / 2), Eigen::Vector3d(0, 0.1, 0)), ContactType::kRigid, 0.5}};
  CooperativeModel model(robots, box, grasps, gravity ? Eigen::Vector3d(0, 0, -9.81) : Eigen::Vector3d::Zero(), false);
  const Transform X_WO = Transform::Translation({0.45, 0, 0.2});
  const std::vector<Eigen::VectorXd> seeds = {deg({0, 30, -150, 0, -60, 0}), deg({0, 45, -135, 0, 45, 0}),
                                              deg({90, 30, -150, 0, -60, 0}), deg({-90, 30, -150, 0, -60, 0}),
                                              deg({0, 10, -170, 30, -40, 30})};
  CooperativeState state = closedState(model, X_WO, {seeds, seeds});
  return {model, state};
}

CooperativeFixture twoPandasHoldingBox(bool gravity) {
  const RobotModel arm = panda();
  std::vector<CooperatingRobot> robots = {{"left", arm, Transform::Translation({0, -0.3, 0}), arm.toolFrame()},
                                          {"right", arm, Transform::Translation({0, 0.3, 0}), arm.toolFrame()}};
  RigidObject box = solidBox(Eigen::Vector3d(0.3, 0.2, 0.1), 1.5 / (0.3 * 0.2 * 0.1));
  box.name = "box";
  std::vector<Grasp> grasps = {{Transform(rotationX(-M_PI / 2), Eigen::Vector3d(0, -0.1, 0)), ContactType::kRigid, 0.5},
                               {Transform(rotationX(M_PI / 2), Eigen::Vector3d(0, 0.1, 0)), ContactType::kRigid, 0.5}};
  CooperativeModel model(robots, box, grasps, gravity ? Eigen::Vector3d(0, 0, -9.81) : Eigen::Vector3d::Zero(), false);
  const std::vector<RobotStart> starts = {{std::nullopt, std::nullopt, {}, deg({0, 0, 0, -90, 90, 90, 0})},
                                          {std::nullopt, std::nullopt, {}, deg({0, 0, 0, -90, -90, 90, 0})}};
  return {model, closedInitialState(model, {}, Transform::Translation({0.5, 0, 0.55}), starts)};
}

CooperativeFixture ringOfPuma560(int count, const RobotModel& puma, ContactType contact, double friction) {
  const int flange = puma.frameIndex("dh6");
  std::vector<CooperatingRobot> robots;
  std::vector<Grasp> grasps;
  for (int i = 0; i < count; ++i) {
    const double angle = 2 * M_PI * i / count;
    const Eigen::Vector3d radial(std::cos(angle), std::sin(angle), 0);
    // The base looks at the disk (its x axis inward); the grasp's z axis points into the disk.
    robots.push_back({"arm" + std::to_string(i), puma, Transform(rotationZ(angle + M_PI), 0.6 * radial), flange});
    const Eigen::Matrix3d R_OG = rotationZ(angle) * rotationY(-M_PI / 2);
    grasps.push_back({Transform(R_OG, 0.12 * radial), contact, friction});
  }
  RigidObject disk = solidCylinder(0.12, 0.05, 2.0 / (M_PI * 0.12 * 0.12 * 0.05));
  disk.name = "disk";
  CooperativeModel model(robots, disk, grasps, Eigen::Vector3d(0, 0, -9.81), false);
  const std::vector<Eigen::VectorXd> seeds = {deg({0, 30, -150, 0, -60, 0}), deg({0, 45, -135, 0, 45, 0}),
                                              deg({0, 10, -170, 30, -40, 30}), deg({20, 40, -140, 10, -50, 0})};
  std::vector<std::vector<Eigen::VectorXd>> all(static_cast<std::size_t>(count), seeds);
  return {model, closedState(model, Transform::Translation({0, 0, 0.25}), all)};
}

CooperativeFixture hexapodHoldingPlate(bool gravity) {
  const HexapodGeometry geometry = symmetricHexapod(0.3, 0.2, 10 * M_PI / 180, 10 * M_PI / 180, 0.35, 0.6);
  RigidObject plate = solidBox({0.4, 0.4, 0.05}, 5.0 / (0.4 * 0.4 * 0.05));
  plate.com_O = Eigen::Vector3d(0, 0, 0.03);
  const Transform X_WP = Transform::Translation({0, 0, 0.42});
  CooperativeModel model(hexapodLegs(geometry), plate, hexapodGrasps(geometry),
                         gravity ? Eigen::Vector3d(0, 0, -9.81) : Eigen::Vector3d::Zero(), false);
  CooperativeState state;
  state.q = hexapodLegJoints(geometry, X_WP);
  state.v = Eigen::VectorXd::Zero(model.nv());
  state.X_WO = X_WP;
  state.V_WC = Motion::Zero();
  return {model, state};
}

void setRandomClosedChainVelocity(const CooperativeModel& model, CooperativeData& data, CooperativeState& state,
                                  std::mt19937& rng, double speed) {
  state.v.setZero();
  state.V_WC = Motion::Zero();
  updateClosedChainKinematics(model, data, state);
  const int N = model.nv(), d = model.objectDof();
  Eigen::MatrixXd constraint(model.numContactComponents(), N + d);
  constraint << data.A, -data.W.transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(constraint, Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  int rank = 0;
  for (int i = 0; i < s.size(); ++i) rank += s[i] > 1e-10 * s[0] ? 1 : 0;
  const Eigen::MatrixXd null_space = svd.matrixV().rightCols(N + d - rank);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd x = null_space * Eigen::VectorXd::NullaryExpr(null_space.cols(), [&] { return normal(rng); });
  const double scale = speed / x.head(N).cwiseAbs().maxCoeff();
  state.v = scale * x.head(N);
  state.V_WC = Motion::FromVector(model.fromObjectComponents(scale * x.tail(d)));
}

GeneralContactFixture finishingCell(const SlidingFriction& friction, const Eigen::Vector2d& s_F, bool gravity) {
  const HexapodGeometry geometry = symmetricHexapod(0.3, 0.2, 10 * M_PI / 180, 10 * M_PI / 180, 0.35, 0.6);
  RigidObject part = solidBox({0.4, 0.4, 0.15}, 8.0 / (0.4 * 0.4 * 0.15));
  part.name = "workpiece";
  part.com_O = Eigen::Vector3d(0, 0, 0.06);
  const Transform X_WP = Transform::Translation({0, 0, 0.42});
  // The patch: the cylinder's axis along −x of O, its crest (φ = 0) on top at z = 0.18 m in O.
  auto crest = std::make_shared<CylinderSurface>(Transform(rotationY(-M_PI / 2), Eigen::Vector3d(0, 0, 0.1)), 0.08,
                                                 Eigen::Vector2d(-0.15, 0.15), Eigen::Vector2d(-0.6, 0.6));
  std::vector<CooperatingRobot> robots = hexapodLegs(geometry);
  std::vector<TaskContact> contacts;
  for (const Grasp& grasp : hexapodGrasps(geometry)) contacts.push_back(TaskContact::rigid(grasp.X_OG));
  const Transform X_WB = Transform::Translation({-0.45, 0.1, 0.8});
  robots.push_back({"scara", scara(), X_WB, scara().toolFrame()});
  Eigen::Matrix<double, Eigen::Dynamic, 3> heading(1, 3);
  heading << 0, 0, 1;
  contacts.push_back(TaskContact::sliding(crest, heading, friction));
  GeneralContactModel model(robots, part, contacts, gravity ? Eigen::Vector3d(0, 0, -9.81) : Eigen::Vector3d::Zero());

  GeneralContactState state;
  state.task.X_WO = X_WP;
  state.task.V_WC = Motion::Zero();
  state.task.s_F = s_F;
  state.task.s_F_dot = Eigen::Vector2d::Zero();
  // The SCARA's joints from its closed-form kinematics: the tool tip at the patch point,
  // z_tip = z_base − d_3 − 0.1, the planar arm (0.4 m, 0.25 m) elbow-right.
  const Eigen::Vector3d target = X_WB.inverse().transformPoint(X_WP.transformPoint(crest->frameAt(s_F).r));
  const double a1 = 0.4, a2 = 0.25;
  const double cos_elbow = (target.head<2>().squaredNorm() - a1 * a1 - a2 * a2) / (2 * a1 * a2);
  const double q2 = -std::acos(cos_elbow);
  const double q1 = std::atan2(target.y(), target.x()) - std::atan2(a2 * std::sin(q2), a1 + a2 * std::cos(q2));
  state.q = Eigen::VectorXd::Zero(model.nv());
  state.q.head(36) = hexapodLegJoints(geometry, X_WP);
  state.q.tail<4>() << q1, q2, -target.z() - 0.1, 0.3;
  state.v = Eigen::VectorXd::Zero(model.nv());
  return {model, state};
}

void setTaskVelocity(const GeneralContactModel& model, GeneralContactState& state, const Eigen::VectorXd& s_dot) {
  state.task.V_WC = Motion(s_dot.head<3>(), s_dot.segment<3>(3));
  state.task.s_F_dot = s_dot.segment(6, model.numFriction());
  state.v.setZero();
  GeneralContactData data(model);
  updateGeneralContactTerms(model, data, state);
  const Eigen::VectorXd components = data.task.T * s_dot;
  for (int i = 0; i < model.numRobots(); ++i) {
    const int n = model.robot(i).model.nv(), c = model.componentOffset(i), offset = model.jointOffset(i);
    state.v.segment(offset, n) = data.J.block(c, offset, n, n).partialPivLu().solve(components.segment(c, n));
  }
}

}  // namespace coopdyn::test
