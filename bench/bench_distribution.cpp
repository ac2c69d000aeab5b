// Load distribution: one weighted least-squares distribution for two PUMA 560 in motion (the
// arms' and the object's dynamic loads included) by the star-structured solve, the paper's closed
// form and the general lexicographic solver, beside a dense KKT solve of the same problem with
// Eigen; and the QP with friction cones and torque limits for four point contacts, cold and warm
// started, beside Ipopt on the same QP.
#include <memory>
#include <random>

#include <Eigen/LU>
#include <benchmark/benchmark.h>

#include "coopdyn/coopdyn.hpp"
#include "ratio_reporter.hpp"
#include "support/cooperative_fixtures.hpp"
#include "support/ipopt_qp.hpp"
#include "support/test_robots.hpp"

namespace {

using namespace coopdyn;

struct System {
  test::CooperativeFixture fixture;
  CooperativeData cdata;
  LoadDistributionData ddata;
  ClosedChainMotion motion;
  Eigen::VectorXd weights;
  explicit System(test::CooperativeFixture f)
      : fixture(std::move(f)), cdata(fixture.model), ddata(fixture.model), motion(fixture.model) {
    std::mt19937 rng(4);
    test::setRandomClosedChainVelocity(fixture.model, cdata, fixture.state, rng, 0.5);
    motion.state = fixture.state;
    std::uniform_real_distribution<double> accel(-1, 1);
    motion.dV_WC = Eigen::Matrix<double, 6, 1>::NullaryExpr([&] { return accel(rng); });
    completeMotionFromObject(fixture.model, cdata, motion);
    weights = Eigen::VectorXd::LinSpaced(fixture.model.nv(), 0.5, 2.0);
  }
};

System& twoPumas() {
  static System system(test::twoPuma560HoldingBox(true, test::physicalPuma560()));
  return system;
}

// One distribution per iteration, the dynamic loads included, by `distribute`.
template <typename Distribute>
void distributionWithLoads(benchmark::State& state, Distribute distribute) {
  System& s = twoPumas();
  for (auto _ : state) {
    updateDynamicLoads(s.fixture.model, s.cdata, s.ddata, s.motion);
    distribute(s);
    benchmark::DoNotOptimize(s.ddata.tau.data());
  }
}
void coopdynStar(benchmark::State& state) {
  distributionWithLoads(state, [](System& s) { distributeLoad(s.fixture.model, s.cdata, s.ddata, s.weights); });
}
void coopdynClosedForm(benchmark::State& state) {
  distributionWithLoads(state, [](System& s) { distributeLoadClosedForm(s.fixture.model, s.cdata, s.ddata, s.weights); });
}
void coopdynLexicographic(benchmark::State& state) {
  distributionWithLoads(state,
                        [](System& s) { distributeLoadLexicographic(s.fixture.model, s.cdata, s.ddata, s.weights); });
}
void coopdynDynamicLoads(benchmark::State& state) {
  System& s = twoPumas();
  for (auto _ : state) {
    updateDynamicLoads(s.fixture.model, s.cdata, s.ddata, s.motion);
    benchmark::DoNotOptimize(s.ddata.D.data());
  }
}
void coopdynStarSolveOnly(benchmark::State& state) {
  System& s = twoPumas();
  updateDynamicLoads(s.fixture.model, s.cdata, s.ddata, s.motion);
  for (auto _ : state) {
    distributeLoad(s.fixture.model, s.cdata, s.ddata, s.weights);
    benchmark::DoNotOptimize(s.ddata.tau.data());
  }
}
// The textbook way: the KKT system of min ½‖W(D + AᵀF)‖² s.t. W F = P, densely with Eigen's LU.
void eigenDenseKkt(benchmark::State& state) {
  System& s = twoPumas();
  const int K = s.fixture.model.numContactComponents(), d = s.fixture.model.objectDof();
  for (auto _ : state) {
    updateDynamicLoads(s.fixture.model, s.cdata, s.ddata, s.motion);
    const Eigen::MatrixXd AQ = s.cdata.A * s.weights.cwiseAbs2().asDiagonal();
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(K + d, K + d);
    kkt.topLeftCorner(K, K) = AQ * s.cdata.A.transpose();
    kkt.topRightCorner(K, d) = -s.cdata.W.transpose();
    kkt.bottomLeftCorner(d, K) = s.cdata.W;
    Eigen::VectorXd rhs(K + d);
    rhs << -AQ * s.ddata.D, s.ddata.P;
    const Eigen::VectorXd x = kkt.partialPivLu().solve(rhs);
    s.ddata.tau = s.ddata.D + s.cdata.A.transpose() * x.head(K);
    benchmark::DoNotOptimize(s.ddata.tau.data());
  }
}

struct FourContacts {
  System system{test::ringOfPuma560(4, test::physicalPuma560(), ContactType::kPointWithFriction, 0.3)};
  std::unique_ptr<LimitedLoadDistribution> limited;
  FourContacts() {
    // Torque limits near the unlimited optimum's torques, so that some are active.
    CooperativeModel& model = system.fixture.model;
    std::vector<CooperatingRobot> robots;
    std::vector<Grasp> grasps;
    updateDynamicLoads(model, system.cdata, system.ddata, system.motion);
    distributeLoad(model, system.cdata, system.ddata, Eigen::VectorXd::Ones(model.nv()));
    for (int i = 0; i < model.numRobots(); ++i) {
      robots.push_back(model.robot(i));
      const Eigen::VectorXd tau = system.ddata.tau.segment(model.jointOffset(i), 6).cwiseAbs();
      robots.back().model = robots.back().model.withEffortLimits((1.5 * tau).cwiseMax(0.5));
      grasps.push_back(model.grasp(i));
    }
    model = CooperativeModel(robots, model.object(), grasps, model.gravity(), model.planar());
    limited = std::make_unique<LimitedLoadDistribution>(model);
  }
};

FourContacts& fourContacts() {
  static FourContacts system;
  return system;
}

void coopdynQp(benchmark::State& state, bool warm) {
  FourContacts& f = fourContacts();
  System& s = f.system;
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(s.fixture.model.nv());
  updateDynamicLoads(s.fixture.model, s.cdata, s.ddata, s.motion);
  for (auto _ : state) {
    const auto result = f.limited->distribute(s.fixture.model, s.cdata, s.ddata, unit, warm);
    if (!result.feasible) state.SkipWithError(result.infeasibility.c_str());
    benchmark::DoNotOptimize(s.ddata.tau.data());
  }
  state.counters["active"] = static_cast<double>(f.limited->solver().activeInequalities().size());
  state.counters["inequalities"] = f.limited->numInequalities();
}
void coopdynQpCold(benchmark::State& state) { coopdynQp(state, false); }
void coopdynQpWarm(benchmark::State& state) { coopdynQp(state, true); }

// Ipopt on the same QP (objective and constraints as LimitedLoadDistribution builds them).
void ipoptQp(benchmark::State& state) {
  FourContacts& f = fourContacts();
  System& s = f.system;
  const CooperativeModel& model = s.fixture.model;
  updateDynamicLoads(model, s.cdata, s.ddata, s.motion);
  const Eigen::MatrixXd H = s.cdata.A * s.cdata.A.transpose();
  const Eigen::VectorXd g = s.cdata.A * s.ddata.D;
  Eigen::MatrixXd C(0, model.numContactComponents());
  Eigen::VectorXd c(0);
  {
    const double mu = 0.3 * std::cos(M_PI / 16);
    std::vector<Eigen::RowVectorXd> rows;
    std::vector<double> rhs;
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 16; ++k) {
        Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(12);
        r[3 * i] = -std::cos(2 * M_PI * k / 16);
        r[3 * i + 1] = -std::sin(2 * M_PI * k / 16);
        r[3 * i + 2] = mu;
        rows.push_back(r);
        rhs.push_back(0);
      }
    }
    for (int j = 0; j < model.nv(); ++j) {
      const int robot = j / 6;
      const double limit = model.robot(robot).model.joint(j % 6).effort_limit;
      rows.push_back(-s.cdata.A.col(j).transpose());
      rhs.push_back(-(limit - s.ddata.D[j]));
      rows.push_back(s.cdata.A.col(j).transpose());
      rhs.push_back(-limit - s.ddata.D[j]);
    }
    C.resize(static_cast<Eigen::Index>(rows.size()), 12);
    c.resize(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      C.row(static_cast<Eigen::Index>(r)) = rows[r];
      c[static_cast<Eigen::Index>(r)] = rhs[r];
    }
  }
  const Eigen::MatrixXd E = s.cdata.W;
  const Eigen::VectorXd e = s.ddata.P;
  for (auto _ : state) {
    const test::IpoptQpResult result = test::solveQpWithIpopt(H, g, E, e, C, c);
    benchmark::DoNotOptimize(result.x.data());
  }
}

}  // namespace

BENCHMARK(coopdynStar)->Name("coopdyn/two_puma560_weighted_distribution")->Unit(benchmark::kMicrosecond);
BENCHMARK(coopdynDynamicLoads)->Name("coopdyn/two_puma560_dynamic_loads_only")->Unit(benchmark::kMicrosecond);
BENCHMARK(coopdynStarSolveOnly)->Name("coopdyn/two_puma560_star_solve_only")->Unit(benchmark::kMicrosecond);
BENCHMARK(coopdynClosedForm)->Name("coopdyn_closed_form/two_puma560_weighted_distribution")->Unit(benchmark::kMicrosecond);
BENCHMARK(coopdynLexicographic)->Name("coopdyn_lexicographic/two_puma560_weighted_distribution")->Unit(benchmark::kMicrosecond);
BENCHMARK(eigenDenseKkt)->Name("Eigen_dense_KKT/two_puma560_weighted_distribution")->Unit(benchmark::kMicrosecond);
BENCHMARK(coopdynQpWarm)->Name("coopdyn/four_point_contacts_limited_qp")->Unit(benchmark::kMicrosecond);
BENCHMARK(coopdynQpCold)->Name("coopdyn_cold/four_point_contacts_limited_qp")->Unit(benchmark::kMicrosecond);
BENCHMARK(ipoptQp)->Name("Ipopt/four_point_contacts_limited_qp")->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) { return coopdyn::bench::runWithRatios(argc, argv); }
