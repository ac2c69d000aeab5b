// How a robot's end-effector holds the object at a grasp. The contact wrench is the one the
// robot exerts on the object, written in a basis B (columns [f; n], in the grasp frame G's axes,
// about G's origin): w_G = B F, F ∈ R^k. Planar systems (motion in the world x–y plane) use the
// in-plane components only.
//
//   type                   spatial basis (k)                     planar basis (k)
//   rigid                  all six (6)                           f_x, f_y, n_z (3)
//   point_with_friction    f_x, f_y, f_z (3)                     f_x, f_y (2)
//   soft_finger            f_x, f_y, f_z, n_z (4)                f_x, f_y (2)
// The contact normal is G's z axis (into the object); a point contact leaves the relative
// rotation free, a soft finger locks the rotation about the normal.
#pragma once

#include <string>

#include <Eigen/Core>

namespace coopdyn {

enum class ContactType { kRigid, kPointWithFriction, kSoftFinger };

using WrenchBasis = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;

/// Basis B (6 × k) of the contact wrench in G's axes.
WrenchBasis contactWrenchBasis(ContactType type, bool planar);
int contactDimension(ContactType type, bool planar);
const char* contactTypeName(ContactType type);
/// "rigid", "point_with_friction", "soft_finger"; throws InputError otherwise.
ContactType contactTypeFromName(const std::string& name);

}  // namespace coopdyn
