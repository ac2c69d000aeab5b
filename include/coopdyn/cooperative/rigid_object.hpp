// The rigid object the robots hold: mass, centre of mass and rotational inertia in the object
// frame O, and the solids from which a user may compute them.
#pragma once

#include <string>

#include <Eigen/Core>

#include "coopdyn/spatial/spatial.hpp"

namespace coopdyn {

struct RigidObject {
  std::string name = "object";
  double mass = 0;                                          ///< kg
  Eigen::Vector3d com_O = Eigen::Vector3d::Zero();          ///< centre of mass C in O (m)
  Eigen::Matrix3d inertia_C = Eigen::Matrix3d::Zero();      ///< rotational inertia about C, O's axes (kg m²)

  /// Spatial inertia about O's origin, in O.
  Inertia inertiaInObjectFrame() const { return Inertia(mass, com_O, inertia_C); }
};

/// Solid box of edge lengths (x, y, z), density ρ, centred on O.
RigidObject solidBox(const Eigen::Vector3d& size, double density);
/// Solid cylinder of radius r and length t along O's z axis, centred on O.
RigidObject solidCylinder(double radius, double length, double density);
/// Solid sphere of radius r centred on O.
RigidObject solidSphere(double radius, double density);

/// Mass positive and finite, inertia symmetric positive definite; throws InputError naming `where`.
void validateObject(const RigidObject& object, const std::string& where);

}  // namespace coopdyn
