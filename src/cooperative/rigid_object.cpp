#include "coopdyn/cooperative/rigid_object.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "coopdyn/common/error.hpp"

namespace coopdyn {

namespace {
void demandPositive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw InputError(std::string(what) + " must be a positive number, got " + std::to_string(value));
  }
}
}  // namespace

RigidObject solidBox(const Eigen::Vector3d& size, double density) {
  demandPositive(size.minCoeff(), "box size");
  demandPositive(density, "density");
  RigidObject object;
  object.mass = density * size.prod();
  const Eigen::Vector3d sq = size.cwiseProduct(size);
  object.inertia_C = (object.mass / 12.0 * Eigen::Vector3d(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y())).asDiagonal();
  return object;
}

RigidObject solidCylinder(double radius, double length, double density) {
  demandPositive(radius, "cylinder radius");
  demandPositive(length, "cylinder length");
  demandPositive(density, "density");
  RigidObject object;
  object.mass = density * std::numbers::pi * radius * radius * length;
  const double transverse = object.mass * (3 * radius * radius + length * length) / 12.0;
  object.inertia_C = Eigen::Vector3d(transverse, transverse, object.mass * radius * radius / 2).asDiagonal();
  return object;
}

RigidObject solidSphere(double radius, double density) {
  demandPositive(radius, "sphere radius");
  demandPositive(density, "density");
  RigidObject object;
  object.mass = density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  object.inertia_C = Eigen::Matrix3d::Identity() * (0.4 * object.mass * radius * radius);
  return object;
}

void validateObject(const RigidObject& object, const std::string& where) {
  if (!std::isfinite(object.mass) || !(object.mass > 0)) {
    std::ostringstream out;
    out << "object mass must be a positive finite number, got " << object.mass << " kg";
    throw InputError(InputLocation(where), out.str());
  }
  if (!object.com_O.allFinite() || !object.inertia_C.allFinite()) {
    throw InputError(InputLocation(where), "object centre of mass and inertia must be finite");
  }
  const Eigen::Matrix3d& I = object.inertia_C;
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1e-300, I.cwiseAbs().maxCoeff())) {
    throw InputError(InputLocation(where), "object inertia must be symmetric");
  }
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (!(moments.minCoeff() > 0)) {
    std::ostringstream out;
    out << "object inertia is not positive definite (principal moments " << moments.transpose() << " kg m^2)";
    throw InputError(InputLocation(where), out.str());
  }
  // A rigid body's principal moments obey the triangle inequality: I₁ + I₂ ≥ I₃ (equality: a lamina).
  if (moments[0] + moments[1] < moments[2] * (1 - 1e-9)) {
    std::ostringstream out;
    out << "object inertia is not a rigid body's: its principal moments " << moments.transpose()
        << " kg m^2 break the triangle inequality I1 + I2 >= I3";
    throw InputError(InputLocation(where), out.str());
  }
  if (object.mass > 1e6) {
    std::ostringstream out;
    out << "object mass " << object.mass << " kg is beyond what coopdyn takes (at most 1e6 kg): check the units or density";
    throw InputError(InputLocation(where), out.str());
  }
}

}  // namespace coopdyn
