// A robot from a URDF file and its dynamics in a few lines: the README's C++ example, and the
// program the consumer tests build against the installed package with other compiler flags.
#include <cmath>
#include <iomanip>
#include <iostream>

#include "coopdyn/coopdyn.hpp"

namespace {

// Fixed six decimals, tiny values as zero: the same text whatever instructions computed it.
template <typename Matrix>
Eigen::MatrixXd printable(const Matrix& m) {
  return m.unaryExpr([](double x) { return std::abs(x) < 5e-7 ? 0.0 : x; });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: urdf_dynamics ROBOT.urdf\n";
    return 2;
  }
  try {
    const coopdyn::RobotModel model = coopdyn::robotFromUrdfFile(argv[1]);
    coopdyn::RobotData data(model);  // preallocated work space: reuse it every control tick

    const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nq(), 0.3);
    const Eigen::VectorXd v = Eigen::VectorXd::Constant(model.nv(), 0.1);
    const Eigen::VectorXd a = Eigen::VectorXd::Zero(model.nv());

    std::cout << std::fixed << std::setprecision(6);
    std::cout << "inverse dynamics tau = " << printable(coopdyn::rnea(model, data, q, v, a)).transpose() << "\n";
    std::cout << "mass matrix M =\n" << printable(coopdyn::crba(model, data, q)) << "\n";
    std::cout << "gravity torques g = " << printable(coopdyn::gravityTorques(model, data, q)).transpose() << "\n";
    std::cout << "tool Jacobian =\n"
              << printable(coopdyn::computeFrameJacobian(model, data, q, model.toolFrame(), coopdyn::ReferenceFrame::kBase))
              << "\n";
    // Back to the tool's pose at q by inverse kinematics, from the zero configuration.
    const coopdyn::Transform X_0T = coopdyn::framePlacement(model, q, model.toolFrame());
    coopdyn::InverseKinematicsOptions options;
    options.orientation = model.nv() >= 6;
    const auto ik = coopdyn::inverseKinematics(model, data, model.toolFrame(), X_0T, Eigen::VectorXd::Zero(model.nv()),
                                               options);
    std::cout << "inverse kinematics: " << (ik.converged ? "converged" : "failed") << ", tool position error "
              << (ik.position_error < 1e-9 ? "below 1 nm" : "above 1 nm") << "\n";
  } catch (const coopdyn::InputError& error) {
    std::cerr << error.what() << "\n";
    return 1;
  }
  return 0;
}
