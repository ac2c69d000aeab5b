// PUMA 560: RNEA, CRBA, ABA, frame Jacobian and forward kinematics, coopdyn beside Orocos KDL in
// the same binary. Each call includes its own kinematics (cold), as a control loop would call it.
#include <random>

#include <benchmark/benchmark.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "coopdyn/coopdyn.hpp"
#include "ratio_reporter.hpp"
#include "support/kdl_oracle.hpp"

namespace {

using namespace coopdyn;

struct Puma {
  RobotModel model = puma560();
  RobotData data{model};
  KDL::Chain chain;
  Eigen::VectorXd q, v, a, tau;
  KDL::JntArray kq{6}, kv{6}, ka{6}, ktau{6}, kout{6};
  KDL::Wrenches no_wrench{6, KDL::Wrench::Zero()};

  Puma() {
    std::vector<DhRow> rows(6);
    for (int i = 0; i < 6; ++i) {
      const auto& dh = model.frame(model.frameIndex("dh" + std::to_string(i + 1)));
      rows[i].inertia = dh.X_LF.actInverse(model.link(i).inertia);
    }
    const double half_pi = 1.5707963267948966;
    const double a_[] = {0, 0.4318, 0.0203, 0, 0, 0}, alpha[] = {half_pi, 0, -half_pi, half_pi, -half_pi, 0},
                 d[] = {0, 0, 0.15005, 0.4318, 0, 0};
    for (int i = 0; i < 6; ++i) {
      rows[i].a = a_[i];
      rows[i].alpha = alpha[i];
      rows[i].d = d[i];
    }
    chain = test::kdlChainFromStandardDh(rows);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    q = Eigen::VectorXd::NullaryExpr(6, [&] { return u(rng); });
    v = Eigen::VectorXd::NullaryExpr(6, [&] { return u(rng); });
    a = Eigen::VectorXd::NullaryExpr(6, [&] { return u(rng); });
    tau = Eigen::VectorXd::NullaryExpr(6, [&] { return 10 * u(rng); });
    for (unsigned i = 0; i < 6; ++i) {
      kq(i) = q[i];
      kv(i) = v[i];
      ka(i) = a[i];
      ktau(i) = tau[i];
    }
  }
};

Puma& puma() {
  static Puma instance;
  return instance;
}
const KDL::Vector kGravity(0, 0, -9.81);

void coopdynRnea(benchmark::State& state) {
  Puma& p = puma();
  for (auto _ : state) benchmark::DoNotOptimize(rnea(p.model, p.data, p.q, p.v, p.a).data());
}
void kdlRnea(benchmark::State& state) {
  Puma& p = puma();
  KDL::ChainIdSolver_RNE solver(p.chain, kGravity);
  for (auto _ : state) benchmark::DoNotOptimize(solver.CartToJnt(p.kq, p.kv, p.ka, p.no_wrench, p.kout));
}
void coopdynCrba(benchmark::State& state) {
  Puma& p = puma();
  for (auto _ : state) benchmark::DoNotOptimize(crba(p.model, p.data, p.q).data());
}
void kdlMass(benchmark::State& state) {
  Puma& p = puma();
  KDL::ChainDynParam solver(p.chain, kGravity);
  KDL::JntSpaceInertiaMatrix M(6);
  for (auto _ : state) benchmark::DoNotOptimize(solver.JntToMass(p.kq, M));
}
void coopdynAba(benchmark::State& state) {
  Puma& p = puma();
  for (auto _ : state) benchmark::DoNotOptimize(aba(p.model, p.data, p.q, p.v, p.tau).data());
}
void kdlForwardDynamics(benchmark::State& state) {
  Puma& p = puma();
  KDL::ChainFdSolver_RNE solver(p.chain, kGravity);
  for (auto _ : state) benchmark::DoNotOptimize(solver.CartToJnt(p.kq, p.kv, p.ktau, p.no_wrench, p.kout));
}
void coopdynJacobian(benchmark::State& state) {
  Puma& p = puma();
  const int frame = p.model.frameIndex("dh6");
  for (auto _ : state) {
    benchmark::DoNotOptimize(computeFrameJacobian(p.model, p.data, p.q, frame, ReferenceFrame::kBase).data());
  }
}
void kdlJacobian(benchmark::State& state) {
  Puma& p = puma();
  KDL::ChainJntToJacSolver solver(p.chain);
  KDL::Jacobian J(6);
  for (auto _ : state) benchmark::DoNotOptimize(solver.JntToJac(p.kq, J));
}
void coopdynForwardKinematics(benchmark::State& state) {
  Puma& p = puma();
  const int frame = p.model.frameIndex("dh6");
  for (auto _ : state) {
    forwardKinematics(p.model, p.data, p.q);
    benchmark::DoNotOptimize(updateFramePlacement(p.model, p.data, frame).translation().data());
  }
}
void kdlForwardKinematics(benchmark::State& state) {
  Puma& p = puma();
  KDL::ChainFkSolverPos_recursive solver(p.chain);
  KDL::Frame X;
  for (auto _ : state) benchmark::DoNotOptimize(solver.JntToCart(p.kq, X));
}

BENCHMARK(coopdynRnea)->Name("coopdyn/puma560_rnea");
BENCHMARK(kdlRnea)->Name("KDL/puma560_rnea");
BENCHMARK(coopdynCrba)->Name("coopdyn/puma560_mass_matrix");
BENCHMARK(kdlMass)->Name("KDL/puma560_mass_matrix");
BENCHMARK(coopdynAba)->Name("coopdyn/puma560_forward_dynamics");
BENCHMARK(kdlForwardDynamics)->Name("KDL/puma560_forward_dynamics");
BENCHMARK(coopdynJacobian)->Name("coopdyn/puma560_jacobian");
BENCHMARK(kdlJacobian)->Name("KDL/puma560_jacobian");
BENCHMARK(coopdynForwardKinematics)->Name("coopdyn/puma560_forward_kinematics");
BENCHMARK(kdlForwardKinematics)->Name("KDL/puma560_forward_kinematics");

}  // namespace

int main(int argc, char** argv) { return coopdyn::bench::runWithRatios(argc, argv); }
