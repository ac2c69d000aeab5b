// A robot from a URDF file and its dynamics in a few lines: the README's C++ example.
#include <iostream>

#include "coopdyn/coopdyn.hpp"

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

    std::cout << "inverse dynamics tau = " << coopdyn::rnea(model, data, q, v, a).transpose() << "\n";
    std::cout << "mass matrix M =\n" << coopdyn::crba(model, data, q) << "\n";
    std::cout << "gravity torques g = " << coopdyn::gravityTorques(model, data, q).transpose() << "\n";
    std::cout << "tool Jacobian =\n"
              << coopdyn::computeFrameJacobian(model, data, q, model.toolFrame(), coopdyn::ReferenceFrame::kBase)
              << "\n";
  } catch (const coopdyn::InputError& error) {
    std::cerr << error.what() << "\n";
    return 1;
  }
  return 0;
}
