// One closed-chain forward-dynamics solve (joint accelerations and contact wrenches from
// torques, the arms' dynamics included): coopdyn's star-structured solve beside its dense KKT
// solve and MuJoCo's mj_forward on the same welded system, and the growth with the number of
// robots L around one object.
#include <map>
#include <memory>
#include <random>

#include <benchmark/benchmark.h>

#include "coopdyn/coopdyn.hpp"
#include "ratio_reporter.hpp"
#include "support/cooperative_fixtures.hpp"
#include "support/mujoco_oracle.hpp"
#include "support/test_robots.hpp"

namespace {

using namespace coopdyn;

struct System {
  test::CooperativeFixture fixture;
  CooperativeData data;
  Eigen::VectorXd tau;
  explicit System(test::CooperativeFixture f)
      : fixture(std::move(f)), data(fixture.model), tau(Eigen::VectorXd::Constant(fixture.model.nv(), 0.5)) {
    std::mt19937 rng(2);
    test::setRandomClosedChainVelocity(fixture.model, data, fixture.state, rng, 0.5);
  }
};

System& twoPumas() {
  static System system(test::twoPuma560HoldingBox(true, test::physicalPuma560()));
  return system;
}

// Two seven-joint arms: the catalogue's Panda, with the self-motion of each.
System& twoPandas() {
  static System system(test::twoPandasHoldingBox());
  return system;
}

System& ring(int robots) {
  static std::map<int, std::unique_ptr<System>> systems;
  auto& s = systems[robots];
  if (!s) s = std::make_unique<System>(test::ringOfPuma560(robots, test::physicalPuma560()));
  return *s;
}

// The star forward dynamics and MuJoCo's on one of the systems above.
template <System& (*system)()>
void starForwardDynamics(benchmark::State& state) {
  System& s = system();
  for (auto _ : state) {
    closedChainForwardDynamics(s.fixture.model, s.data, s.fixture.state, s.tau);
    benchmark::DoNotOptimize(s.data.ddq.data());
  }
}
template <System& (*system)()>
void mujocoForward(benchmark::State& state) {
  System& s = system();
  test::MujocoSystem mujoco(s.fixture.model, s.fixture.state);
  mujoco.setState(s.fixture.state, s.tau);
  for (auto _ : state) {
    mj_forward(mujoco.model(), mujoco.data());
    benchmark::DoNotOptimize(mujoco.data()->qacc);
  }
}
void coopdynDenseKkt(benchmark::State& state) {
  System& s = twoPumas();
  for (auto _ : state) {
    kktForwardDynamics(s.fixture.model, s.data, s.fixture.state, s.tau);
    benchmark::DoNotOptimize(s.data.ddq.data());
  }
}

void ringStar(benchmark::State& state) {
  System& s = ring(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    closedChainForwardDynamics(s.fixture.model, s.data, s.fixture.state, s.tau);
    benchmark::DoNotOptimize(s.data.ddq.data());
  }
  state.counters["robots"] = static_cast<double>(state.range(0));
}
void ringDenseKkt(benchmark::State& state) {
  System& s = ring(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    kktForwardDynamics(s.fixture.model, s.data, s.fixture.state, s.tau);
    benchmark::DoNotOptimize(s.data.ddq.data());
  }
  state.counters["robots"] = static_cast<double>(state.range(0));
}
void ringMujoco(benchmark::State& state) {
  System& s = ring(static_cast<int>(state.range(0)));
  test::MujocoSystem mujoco(s.fixture.model, s.fixture.state);
  mujoco.setState(s.fixture.state, s.tau);
  for (auto _ : state) {
    mj_forward(mujoco.model(), mujoco.data());
    benchmark::DoNotOptimize(mujoco.data()->qacc);
  }
  state.counters["robots"] = static_cast<double>(state.range(0));
}

BENCHMARK(starForwardDynamics<twoPumas>)->Name("coopdyn/two_puma560_closed_chain_forward_dynamics")->Unit(benchmark::kMicrosecond);
BENCHMARK(coopdynDenseKkt)->Name("coopdyn_dense_kkt/two_puma560_closed_chain_forward_dynamics")->Unit(benchmark::kMicrosecond);
BENCHMARK(mujocoForward<twoPumas>)->Name("MuJoCo/two_puma560_closed_chain_forward_dynamics")->Unit(benchmark::kMicrosecond);
BENCHMARK(ringStar)->Name("coopdyn/ring_closed_chain_forward_dynamics")->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK(ringDenseKkt)->Name("coopdyn_dense_kkt/ring_closed_chain_forward_dynamics")->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK(ringMujoco)->Name("MuJoCo/ring_closed_chain_forward_dynamics")->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);

// One controller update for the same two arms, beside one star forward-dynamics call (the
// reporter prints each as a ratio to the decoupled controller's update: ≥ 0.5 for the forward
// dynamics is the bound of two calls).
struct ControlledSystem {
  System& system = twoPumas();
  ObjectTrajectory reference;
  Measurement reading;
  Eigen::VectorXd tau;
  ControlledSystem()
      : reference({{0, system.fixture.state.X_WO},
                   {1, Transform(system.fixture.state.X_WO.rotation(),
                                 system.fixture.state.X_WO.translation() + Eigen::Vector3d(0.05, 0.02, 0.03))}},
                  WaypointBlend::kThrough),
        reading(system.fixture.model), tau(system.fixture.model.nv()) {
    reading.time = 0.4;
    reading.q = system.fixture.state.q;
    reading.v = system.fixture.state.v;
  }
};

void decoupledUpdate(benchmark::State& state) {
  ControlledSystem c;
  DecoupledControllerSettings settings;
  settings.internal_force_integral = 10;
  DecoupledController controller(c.system.fixture.model, c.reference, SqueezeProfile(10), settings);
  for (auto _ : state) {
    controller.update(c.reading, c.tau);
    benchmark::DoNotOptimize(c.tau.data());
  }
}
void computedTorqueUpdate(benchmark::State& state) {
  ControlledSystem c;
  ObjectComputedTorqueController controller(c.system.fixture.model, c.reference, SqueezeProfile(10), ObjectGains{});
  for (auto _ : state) {
    controller.update(c.reading, c.tau);
    benchmark::DoNotOptimize(c.tau.data());
  }
}
// Tinós & Terra's law with the left wrist joint 4 failed (from t = 0): Q and P of an 11-joint split.
void passiveJointUpdate(benchmark::State& state) {
  ControlledSystem c;
  PassiveJointControllerSettings settings;
  settings.squeeze_integral = 10;
  settings.faults = {{3, 0.0}};
  PassiveJointController controller(c.system.fixture.model, c.reference, SqueezeProfile(10), settings);
  for (auto _ : state) {
    controller.update(c.reading, c.tau);
    benchmark::DoNotOptimize(c.tau.data());
  }
}
// A 10 s closed-loop run at 1 kHz: plant (RK4 at 1 ms), sensors with noise, decoupled controller.
void closedLoopTenSeconds(benchmark::State& state) {
  ControlledSystem c;
  ClosedLoopOptions options;
  options.plant.duration = 10;
  options.noise = {2e-5, 2e-3, 0.3, 0.02, 7};
  for (auto _ : state) {
    DecoupledController controller(c.system.fixture.model, c.reference, SqueezeProfile(10), DecoupledControllerSettings{});
    const ClosedLoopResult run = runClosedLoop(c.system.fixture.model, c.system.fixture.state, controller, options);
    benchmark::DoNotOptimize(run.plant.samples.back().state.q.data());
  }
}


// The same for two Pandas: the decoupled controller's update with its posture task, beside the
// closed chain's forward dynamics (and that beside MuJoCo's on the welded system).
void pandaDecoupledUpdate(benchmark::State& state) {
  System& s = twoPandas();
  const Transform& X0 = s.fixture.state.X_WO;
  const ObjectTrajectory reference({{0, X0}, {1, Transform(X0.rotation(), X0.translation() + Eigen::Vector3d(0.03, 0.02, 0.02))}},
                                   WaypointBlend::kThrough);
  Measurement reading(s.fixture.model);
  reading.time = 0.4;
  reading.q = s.fixture.state.q;
  reading.v = s.fixture.state.v;
  Eigen::VectorXd tau(s.fixture.model.nv());
  DecoupledControllerSettings settings;
  settings.internal_force_integral = 10;
  settings.posture.preferred = s.fixture.state.q;
  DecoupledController controller(s.fixture.model, reference, SqueezeProfile(10), settings);
  for (auto _ : state) {
    controller.update(reading, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}

BENCHMARK(starForwardDynamics<twoPandas>)->Name("coopdyn/two_panda_closed_chain_forward_dynamics")->Unit(benchmark::kMicrosecond);
BENCHMARK(mujocoForward<twoPandas>)->Name("MuJoCo/two_panda_closed_chain_forward_dynamics")->Unit(benchmark::kMicrosecond);
BENCHMARK(pandaDecoupledUpdate)->Name("coopdyn/two_panda_controller_update")->Unit(benchmark::kMicrosecond);
BENCHMARK(starForwardDynamics<twoPandas>)->Name("star_forward_dynamics/two_panda_controller_update")->Unit(benchmark::kMicrosecond);
BENCHMARK(decoupledUpdate)->Name("coopdyn/two_puma560_controller_update")->Unit(benchmark::kMicrosecond);
BENCHMARK(starForwardDynamics<twoPumas>)->Name("star_forward_dynamics/two_puma560_controller_update")->Unit(benchmark::kMicrosecond);
BENCHMARK(computedTorqueUpdate)->Name("object_computed_torque/two_puma560_controller_update")->Unit(benchmark::kMicrosecond);
BENCHMARK(passiveJointUpdate)->Name("passive_joint/two_puma560_controller_update")->Unit(benchmark::kMicrosecond);
BENCHMARK(closedLoopTenSeconds)->Name("coopdyn/closed_loop_10s_at_1kHz")->Unit(benchmark::kMillisecond)->Iterations(3);

// Mattone & De Luca's finishing cell (six U-P-S legs with 30 passive joints, the SCARA sliding on
// the crest, 40 joints): one forward-dynamics solve by the star elimination beside the dense
// full-coordinate LU (the reporter prints dense / star), one hybrid controller update beside one
// star solve (update / solve: at most 2 is the bound), and one closed-loop second at 1 kHz.
struct Cell {
  test::GeneralContactFixture cell = test::finishingCell(SlidingFriction::viscous(Eigen::Vector2d(5, 5).asDiagonal()));
  GeneralContactData data{cell.model};
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(cell.model.nv());
  Cell() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    test::setTaskVelocity(cell.model, cell.state, Eigen::VectorXd::NullaryExpr(9, [&] { return u(rng); }));
    for (const int j : std::vector<int>{2, 8, 14, 20, 26, 32}) tau[j] = 20;  // the slides carry the workpiece
    updateGeneralContactTerms(cell.model, data, cell.state);
  }
  HybridMotionForceController controller(double duration) const {
    const Eigen::Vector2d s0 = cell.state.task.s_F;
    return HybridMotionForceController(
        cell.model, ObjectTrajectory({{0.0, cell.state.task.X_WO}, {duration, cell.state.task.X_WO}}),
        {{JointTrajectory({{0.0, s0}, {duration, s0 + Eigen::Vector2d(-0.05, 0)}}), 10.0}}, HybridGains{}, 1e-3);
  }
};

Cell& cell() {
  static Cell c;
  return c;
}

void cellStar(benchmark::State& state) {
  Cell& c = cell();
  for (auto _ : state) {
    solveGeneralContactForwardDynamics(c.cell.model, c.data, c.tau);
    benchmark::DoNotOptimize(c.data.ddq.data());
  }
}
void cellDense(benchmark::State& state) {
  Cell& c = cell();
  for (auto _ : state) {
    solveGeneralContactForwardDynamicsDense(c.cell.model, c.data, c.tau);
    benchmark::DoNotOptimize(c.data.ddq.data());
  }
}
void cellTermsAndStar(benchmark::State& state) {
  Cell& c = cell();
  for (auto _ : state) {
    generalContactForwardDynamics(c.cell.model, c.data, c.cell.state, c.tau);
    benchmark::DoNotOptimize(c.data.ddq.data());
  }
}
void cellHybridUpdate(benchmark::State& state) {
  Cell& c = cell();
  HybridMotionForceController controller = c.controller(1.0);
  Measurement reading(c.cell.model);
  reading.time = 0.4;
  reading.q = c.cell.state.q;
  reading.v = c.cell.state.v;
  for (auto _ : state) {
    controller.update(reading, c.tau);
    benchmark::DoNotOptimize(c.tau.data());
  }
}
// One second of the cell in closed loop at 1 kHz (RK4 at 1 ms, sensors with noise, the hybrid
// controller): its time in ms is the closed-loop step's in µs.
void cellClosedLoopSecond(benchmark::State& state) {
  Cell& c = cell();
  SimulationOptions options;
  options.duration = 1.0;
  options.time_step = options.torque_period = 1e-3;
  options.record_every = 10;
  const MeasurementNoise noise{1e-5, 1e-4, 0.2, 0.0, 11};
  for (auto _ : state) {
    HybridMotionForceController controller = c.controller(options.duration);
    const GeneralContactClosedLoopResult run =
        runClosedLoop(c.cell.model, c.cell.state, controller, ClosedLoopOptions{options.torque_period, noise, options});
    benchmark::DoNotOptimize(run.plant.samples.back().state.q.data());
  }
}

BENCHMARK(cellStar)->Name("coopdyn/finishing_cell_forward_dynamics")->Unit(benchmark::kMicrosecond);
BENCHMARK(cellDense)->Name("dense_full_coordinates/finishing_cell_forward_dynamics")->Unit(benchmark::kMicrosecond);
BENCHMARK(cellTermsAndStar)->Name("coopdyn/finishing_cell_terms_and_forward_dynamics")->Unit(benchmark::kMicrosecond);
BENCHMARK(cellHybridUpdate)->Name("coopdyn/finishing_cell_controller_update")->Unit(benchmark::kMicrosecond);
BENCHMARK(cellTermsAndStar)->Name("terms_and_star_forward_dynamics/finishing_cell_controller_update")->Unit(benchmark::kMicrosecond);
BENCHMARK(cellClosedLoopSecond)->Name("coopdyn/finishing_cell_closed_loop_1s_at_1kHz")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) { return coopdyn::bench::runWithRatios(argc, argv); }
