// The hot paths do not allocate: every heap allocation after the first call is counted, both
// operator new and malloc/realloc (Eigen allocates through malloc), by interposing glibc's.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"
#include "support/cooperative_fixtures.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
}

void* operator new(std::size_t size) {
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace coopdyn {
namespace {

template <typename Call>
long allocationsOf(Call call) {
  call();  // the first call may size things
  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) call();
  return g_allocations.load() - before;
}

TEST(AllocationFree, SingleRobotAlgorithms) {
  const RobotModel model = puma560();
  RobotData data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3), v = Eigen::VectorXd::Constant(6, 0.2);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(6, 0.1), tau = Eigen::VectorXd::Constant(6, 1.0);
  const int tool = model.toolFrame();
  EXPECT_EQ(allocationsOf([&] { rnea(model, data, q, v, a); }), 0);
  EXPECT_EQ(allocationsOf([&] { crba(model, data, q); }), 0);
  EXPECT_EQ(allocationsOf([&] { aba(model, data, q, v, tau); }), 0);
  EXPECT_EQ(allocationsOf([&] { computeFrameJacobian(model, data, q, tool, ReferenceFrame::kBase); }), 0);
  EXPECT_EQ(allocationsOf([&] { frameAccelerationBias(model, data, q, v, tool, ReferenceFrame::kBase); }), 0);
  EXPECT_EQ(allocationsOf([&] { computeAllTerms(model, data, q, v); }), 0);
  EXPECT_EQ(allocationsOf([&] { forwardKinematics(model, data, q, v); updateFramePlacements(model, data); }), 0);
}

TEST(AllocationFree, ClosedChainForwardDynamics) {
  test::CooperativeFixture f = test::twoPuma560HoldingBox();
  CooperativeData data(f.model);
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(f.model.nv(), 0.5);
  EXPECT_EQ(allocationsOf([&] { updateClosedChainKinematics(f.model, data, f.state); }), 0);
  EXPECT_EQ(allocationsOf([&] { updateClosedChainTerms(f.model, data, f.state); }), 0);
  EXPECT_EQ(allocationsOf([&] { closedChainForwardDynamics(f.model, data, f.state, tau); }), 0);
  // The hold torque law runs at every stage of a simulation.
  Eigen::VectorXd hold(f.model.nv());
  const Eigen::VectorXd squeeze = Eigen::VectorXd::Constant(f.model.numContactComponents(), 0.1);
  EXPECT_EQ(allocationsOf([&] { staticHoldingTorques(f.model, data, f.state, hold, squeeze); }), 0);
}

// The finishing cell (six U-P-S legs, a SCARA sliding on the crest): its terms and the star
// elimination run at every integrator stage.
TEST(AllocationFree, GeneralContactForwardDynamics) {
  for (const SlidingFriction& friction : {SlidingFriction::viscous(Eigen::Vector2d(5, 5).asDiagonal()), SlidingFriction::coulomb(0.2)}) {
    test::GeneralContactFixture cell = test::finishingCell(friction);
    test::setTaskVelocity(cell.model, cell.state, Eigen::VectorXd::Constant(9, 0.05));
    GeneralContactData data(cell.model);
    const Eigen::VectorXd tau = Eigen::VectorXd::Constant(cell.model.nv(), 0.5);
    EXPECT_EQ(allocationsOf([&] { updateGeneralContactTerms(cell.model, data, cell.state); }), 0);
    EXPECT_EQ(allocationsOf([&] { solveGeneralContactForwardDynamics(cell.model, data, tau); }), 0);
  }
}

// The hybrid motion/force controller on the cell (every J_i square), tracking the pose (eq. 9)
// or commanding the net wrench (eq. 8), with a free-rotation reference and the force integral.
TEST(AllocationFree, HybridControllerUpdates) {
  test::GeneralContactFixture cell = test::finishingCell(SlidingFriction::coulomb(0.2));
  test::setTaskVelocity(cell.model, cell.state, Eigen::VectorXd::Constant(9, 0.02));
  const Transform& X_WO = cell.state.task.X_WO;
  const Eigen::Vector2d s0 = cell.state.task.s_F;
  SlidingContactReference tool{JointTrajectory({{0.0, s0}, {1.0, s0 + Eigen::Vector2d(-0.05, 0)}}), 10.0};
  tool.free_rotations = JointTrajectory({{0.0, Eigen::VectorXd::Zero(1)}, {1.0, Eigen::VectorXd::Constant(1, 0.2)}});
  HybridGains gains;
  gains.force_integral = 5;
  Eigen::VectorXd wrench = Eigen::VectorXd::Zero(6);
  wrench[2] = cell.model.object().mass * 9.81;
  for (const bool eq8 : {false, true}) {
    HybridMotionForceController controller(cell.model, ObjectTrajectory({{0.0, X_WO}, {1.0, X_WO}}), {tool}, gains, 1e-3,
                                           eq8 ? std::optional<JointTrajectory>(JointTrajectory({{0.0, wrench}, {1.0, wrench}}))
                                               : std::nullopt);
    Measurement reading(cell.model);
    reading.q = cell.state.q;
    reading.v = cell.state.v;
    for (Force& wrench_at_wrist : reading.wrench) wrench_at_wrist = Force(Eigen::Vector3d::Constant(1), Eigen::Vector3d::Constant(1));
    Eigen::VectorXd tau(cell.model.nv());
    EXPECT_EQ(allocationsOf([&] {
                reading.time += 1e-3;
                controller.update(reading, tau);
              }),
              0)
        << (eq8 ? "eq. 8" : "eq. 9");
  }
  // The one sensor model reads a general-contact plant without allocating either.
  GeneralContactData data(cell.model);
  updateGeneralContactTerms(cell.model, data, cell.state);
  Sensors sensors({1e-5, 1e-3, 0.3, 0.02, 3});
  Measurement reading(cell.model);
  EXPECT_EQ(allocationsOf([&] { sensors.read(cell.model, 0.1, cell.state, data, reading); }), 0);
}

TEST(AllocationFree, LoadDistribution) {
  test::CooperativeFixture f = test::twoPuma560HoldingBox();
  CooperativeData cdata(f.model);
  LoadDistributionData ddata(f.model);
  ClosedChainMotion motion(f.model);
  motion.state = f.state;
  motion.ddq.setConstant(0.1);
  const Eigen::VectorXd w = Eigen::VectorXd::Constant(f.model.nv(), 1.5);
  EXPECT_EQ(allocationsOf([&] { updateDynamicLoads(f.model, cdata, ddata, motion); }), 0);
  EXPECT_EQ(allocationsOf([&] { distributeLoad(f.model, cdata, ddata, w); }), 0);
  test::CooperativeFixture ring = test::ringOfPuma560(4, puma560(), ContactType::kPointWithFriction, 0.3);
  CooperativeData ring_cdata(ring.model);
  LoadDistributionData ring_ddata(ring.model);
  ClosedChainMotion ring_motion(ring.model);
  ring_motion.state = ring.state;
  updateDynamicLoads(ring.model, ring_cdata, ring_ddata, ring_motion);
  LimitedLoadDistribution limited(ring.model);
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(ring.model.nv());
  EXPECT_EQ(allocationsOf([&] { limited.distribute(ring.model, ring_cdata, ring_ddata, unit, true); }), 0);
  EXPECT_EQ(allocationsOf([&] { limited.distribute(ring.model, ring_cdata, ring_ddata, unit, false); }), 0);
}

TEST(AllocationFree, ControllerUpdates) {
  test::CooperativeFixture f = test::twoPuma560HoldingBox();
  const Transform goal(f.state.X_WO.rotation(), f.state.X_WO.translation() + Eigen::Vector3d(0.05, 0.02, 0.03));
  const ObjectTrajectory reference({{0, f.state.X_WO}, {0.5, goal}, {1, f.state.X_WO}}, WaypointBlend::kThrough);
  Measurement reading(f.model);
  reading.q = f.state.q;
  reading.v = Eigen::VectorXd::Constant(f.model.nv(), 0.01);
  reading.wrench[0] = Force(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, 0.2, 0.3));
  Eigen::VectorXd tau(f.model.nv());
  DecoupledControllerSettings settings;
  settings.internal_force_integral = 10;
  for (const auto choice : {InternalForceChoice::kOrthogonal, InternalForceChoice::kMasterSlave}) {
    settings.internal_forces = choice;
    DecoupledController decoupled(f.model, reference, SqueezeProfile(10, {{0.3, 20, 0.1}}), settings);
    EXPECT_EQ(allocationsOf([&] {
                reading.time += 1e-3;
                decoupled.update(reading, tau);
              }),
              0);
  }
  ObjectComputedTorqueController baseline(f.model, reference, SqueezeProfile(10), ObjectGains{});
  EXPECT_EQ(allocationsOf([&] {
              reading.time += 1e-3;
              baseline.update(reading, tau);
            }),
            0);
  CooperativeData data(f.model);
  updateClosedChainTerms(f.model, data, f.state);
  Sensors sensors({1e-5, 1e-3, 0.3, 0.02, 3});
  EXPECT_EQ(allocationsOf([&] { sensors.read(f.model, 0.1, f.state, data, reading); }), 0);
}

// Redundant arms (two Pandas): the self-motion's posture task, the closure's Cholesky route and
// the passive-joint law's null-space torque.
TEST(AllocationFree, ControllerUpdatesOnRedundantArms) {
  const test::CooperativeFixture f = test::twoPandasHoldingBox();
  const Transform goal(f.state.X_WO.rotation(), f.state.X_WO.translation() + Eigen::Vector3d(0.03, 0.02, 0.02));
  const ObjectTrajectory reference({{0, f.state.X_WO}, {0.5, goal}, {1, f.state.X_WO}}, WaypointBlend::kThrough);
  Measurement reading(f.model);
  reading.q = f.state.q;
  reading.v = Eigen::VectorXd::Constant(f.model.nv(), 0.01);
  Eigen::VectorXd tau(f.model.nv());
  DecoupledControllerSettings settings;
  settings.internal_force_integral = 10;
  settings.posture.preferred = f.state.q + Eigen::VectorXd::Constant(f.model.nv(), 0.1);
  DecoupledController decoupled(f.model, reference, SqueezeProfile(10), settings);
  ObjectComputedTorqueController baseline(f.model, reference, SqueezeProfile(10), ObjectGains{}, settings.posture);
  PassiveJointControllerSettings passive_settings;
  passive_settings.posture = settings.posture;
  PassiveJointController passive(f.model, reference, SqueezeProfile(10), passive_settings);
  passive.update(reading, tau);  // its first update settles its split
  for (Controller* controller : {static_cast<Controller*>(&decoupled), static_cast<Controller*>(&baseline),
                                 static_cast<Controller*>(&passive)}) {
    EXPECT_EQ(allocationsOf([&] {
                reading.time += 1e-3;
                controller->update(reading, tau);
              }),
              0);
  }
}

// The passive-joint law, steady (a fault's new split allocates once, at the fault), for a planar
// pair with joint 1 passive and two PUMA 560 with a passive wrist joint.
TEST(AllocationFree, PassiveJointControllerUpdates) {
  for (const test::CooperativeFixture& f :
       {test::twoPlanarArmsHoldingBar(true, ContactType::kRigid, {0}), test::twoPuma560HoldingBox(true, puma560().withPassiveJoints({3}))}) {
    const ObjectTrajectory reference({{0, f.state.X_WO}, {1, f.state.X_WO}}, WaypointBlend::kStep);
    PassiveJointControllerSettings settings;
    settings.squeeze_integral = 5;
    PassiveJointController controller(f.model, reference, SqueezeProfile(2), settings);
    Measurement reading(f.model);
    reading.q = f.state.q;
    reading.v = Eigen::VectorXd::Constant(f.model.nv(), 0.01);
    Eigen::VectorXd tau(f.model.nv());
    controller.update(reading, tau);
    EXPECT_EQ(allocationsOf([&] {
                reading.time += 1e-3;
                controller.update(reading, tau);
              }),
              0);
  }
}

TEST(AllocationFree, TheCounterCounts) {
  const long before = g_allocations.load();
  static int* volatile sink = nullptr;  // volatile: the compiler may not elide this pair
  sink = new int(3);
  delete sink;
  EXPECT_EQ(g_allocations.load() - before, 1);
  const long before_eigen = g_allocations.load();
  {
    Eigen::VectorXd x(1000);
    x.setRandom();
    sink = reinterpret_cast<int*>(x.data());
  }
  EXPECT_EQ(g_allocations.load() - before_eigen, 1);
}

}  // namespace
}  // namespace coopdyn
