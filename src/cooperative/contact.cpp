#include "coopdyn/cooperative/contact.hpp"

#include <cmath>

#include "coopdyn/common/error.hpp"

namespace coopdyn {

WrenchBasis contactWrenchBasis(ContactType type, bool planar) {
  // Rows: f_x f_y f_z n_x n_y n_z. Each column selects one component.
  std::vector<int> rows;
  switch (type) {
    case ContactType::kRigid:
      rows = planar ? std::vector<int>{0, 1, 5} : std::vector<int>{0, 1, 2, 3, 4, 5};
      break;
    case ContactType::kPointWithFriction:
      rows = planar ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 2};
      break;
    case ContactType::kSoftFinger:
      rows = planar ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 2, 5};
      break;
  }
  WrenchBasis B = WrenchBasis::Zero(6, static_cast<Eigen::Index>(rows.size()));
  for (std::size_t c = 0; c < rows.size(); ++c) B(rows[c], static_cast<Eigen::Index>(c)) = 1;
  return B;
}

int contactDimension(ContactType type, bool planar) { return static_cast<int>(contactWrenchBasis(type, planar).cols()); }

const char* contactTypeName(ContactType type) {
  switch (type) {
    case ContactType::kRigid:
      return "rigid";
    case ContactType::kPointWithFriction:
      return "point_with_friction";
    case ContactType::kSoftFinger:
      return "soft_finger";
  }
  return "?";
}

ContactForceSplit splitContactForce(bool planar, const Eigen::Ref<const Eigen::VectorXd>& F_i) {
  if (planar) return {F_i[1], std::abs(F_i[0])};
  return {F_i[2], std::hypot(F_i[0], F_i[1])};
}

ContactType contactTypeFromName(const std::string& name) {
  for (ContactType type : {ContactType::kRigid, ContactType::kPointWithFriction, ContactType::kSoftFinger}) {
    if (name == contactTypeName(type)) return type;
  }
  throw InputError("unknown contact type '" + name + "': expected rigid, point_with_friction or soft_finger");
}

}  // namespace coopdyn
