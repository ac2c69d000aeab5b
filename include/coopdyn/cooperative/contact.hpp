// How a robot's end-effector holds the object at a grasp. The contact wrench is the one the
// robot exerts on the object, written in a basis B (columns [f; n], in the grasp frame G's axes,
// about G's origin): w_G = B F, F ∈ R^k. Planar systems (motion in the world x–y plane) use the
// in-plane components only.
//
//   type                   spatial basis (k)                     planar basis (k)
//   rigid                  all six (6)                           f_x, f_y, n_z (3)
//   point_with_friction    f_x, f_y, f_z (3)                     f_x, f_y (2)
//   soft_finger            f_x, f_y, f_z, n_z (4)                f_x, f_y (2)
// The contact normal is G's z axis (into the object; in a planar system G's y axis); a point
// contact leaves the relative rotation free, a soft finger locks the rotation about the normal.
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

/// A point contact's or soft finger's force (robot on object) split along its normal, into the
/// object (spatial f_z, planar f_y: compressive when positive), and across it (|f_t|: spatial
/// |(f_x, f_y)|, planar |f_x|), from its components F_i in the basis above.
struct ContactForceSplit {
  double normal = 0;      ///< N
  double tangential = 0;  ///< N
};
ContactForceSplit splitContactForce(bool planar, const Eigen::Ref<const Eigen::VectorXd>& F_i);

}  // namespace coopdyn
