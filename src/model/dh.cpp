#include "coopdyn/model/dh.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace coopdyn {

namespace {

Transform elementaryX(double translation, double angle) {
  return Transform(rotationX(angle), Eigen::Vector3d(translation, 0, 0));
}
Transform elementaryZ(double translation, double angle) {
  return Transform(rotationZ(angle), Eigen::Vector3d(0, 0, translation));
}

// The constant transforms before and after the joint's own motion about (or along) z.
struct DhSplit {
  Transform before;
  Transform after;
};

DhSplit splitRow(DhConvention convention, const DhRow& row) {
  if (convention == DhConvention::kStandard) {
    return {elementaryZ(row.d, row.theta), elementaryX(row.a, row.alpha)};
  }
  return {elementaryX(row.a, row.alpha) * elementaryZ(row.d, row.theta), Transform::Identity()};
}

}  // namespace

RobotModel robotFromDh(const std::string& name, DhConvention convention, const std::vector<DhRow>& rows,
                       const Transform& X_NT, const Eigen::Vector3d& gravity_0) {
  RobotModelBuilder builder(name);
  builder.setGravity(gravity_0);
  builder.addFrame("dh0", -1, Transform::Identity());
  Transform after_previous = Transform::Identity();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const DhRow& row = rows[i];
    const DhSplit split = splitRow(convention, row);
    Joint joint;
    joint.name = "joint" + std::to_string(i + 1);
    joint.type = row.type;
    joint.parent = static_cast<int>(i) - 1;
    joint.X_PJ = after_previous * split.before;
    joint.actuated = row.actuated;
    joint.position_lower = row.position_lower;
    joint.position_upper = row.position_upper;
    joint.effort_limit = row.effort_limit;
    const int link = builder.addLink("link" + std::to_string(i + 1), joint, Eigen::Vector3d::UnitZ(),
                                     split.after.act(row.inertia));
    builder.addFrame("dh" + std::to_string(i + 1), link, split.after);
    after_previous = split.after;
  }
  if (!rows.empty()) builder.addFrame("tool", static_cast<int>(rows.size()) - 1, after_previous * X_NT, true);
  return std::move(builder).build();
}

DhConvention dhConventionFromName(const std::string& name, const InputLocation& where) {
  if (name == "standard") return DhConvention::kStandard;
  if (name == "modified" || name == "craig") return DhConvention::kModified;
  throw InputError(where, "unknown DH convention '" + name + "': expected 'standard' or 'modified'");
}

std::vector<DhRow> dhRowsFromTable(const std::vector<std::string>& columns,
                                   const std::vector<std::vector<double>>& rows, const InputLocation& where) {
  static const std::vector<std::string> kKnown = {
      "type", "a", "alpha", "alpha_deg", "d", "theta", "theta_deg", "mass", "com_x", "com_y", "com_z", "ixx",
      "iyy", "izz", "ixy", "ixz", "iyz", "lower", "upper", "lower_deg", "upper_deg", "effort", "passive"};
  auto column = [&](const std::string& name) -> int {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  };
  for (const std::string& name : columns) {
    if (std::find(kKnown.begin(), kKnown.end(), name) == kKnown.end()) {
      std::string known;
      for (const auto& k : kKnown) known += (known.empty() ? "" : ", ") + k;
      throw InputError(where, "unknown DH column '" + name + "'; known columns: " + known);
    }
  }
  // A column given twice, or one quantity in two units, is ambiguous.
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (std::find(columns.begin(), columns.begin() + static_cast<long>(c), columns[c]) != columns.begin() + static_cast<long>(c)) {
      throw InputError(where, "DH column '" + columns[c] + "' is given twice");
    }
  }
  for (const auto& [radians, degrees] : {std::pair{"alpha", "alpha_deg"}, std::pair{"theta", "theta_deg"},
                                         std::pair{"lower", "lower_deg"}, std::pair{"upper", "upper_deg"}}) {
    if (column(radians) >= 0 && column(degrees) >= 0) {
      throw InputError(where, std::string("DH table gives both '") + radians + "' and '" + degrees + "': give one");
    }
  }
  const bool has_alpha = column("alpha") >= 0 || column("alpha_deg") >= 0;
  const bool has_theta = column("theta") >= 0 || column("theta_deg") >= 0;
  for (const auto& [present, name] : {std::pair{column("a") >= 0, "a"}, std::pair{has_alpha, "alpha (or alpha_deg)"},
                                      std::pair{column("d") >= 0, "d"}, std::pair{has_theta, "theta (or theta_deg)"}}) {
    if (!present) throw InputError(where, std::string("DH table lacks the required column '") + name + "'");
  }
  constexpr double kDeg = std::numbers::pi / 180.0;
  std::vector<DhRow> result;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& values = rows[r];
    const std::string row_name = "DH row " + std::to_string(r + 1);
    if (values.size() != columns.size()) {
      throw InputError(where, expectedGot(row_name + ": number of values (one per column)",
                                          static_cast<long>(columns.size()), static_cast<long>(values.size())));
    }
    for (double value : values) {
      if (!std::isfinite(value)) throw InputError(where, row_name + ": values must be finite numbers");
    }
    auto get = [&](const std::string& name, double fallback) {
      const int c = column(name);
      return c < 0 ? fallback : values[static_cast<std::size_t>(c)];
    };
    DhRow row;
    const double type = get("type", 0);
    if (type != 0 && type != 1) throw InputError(where, row_name + ": type must be 0 (revolute) or 1 (prismatic)");
    row.type = type == 0 ? JointType::kRevolute : JointType::kPrismatic;
    row.a = get("a", 0);
    row.alpha = column("alpha") >= 0 ? get("alpha", 0) : get("alpha_deg", 0) * kDeg;
    row.d = get("d", 0);
    row.theta = column("theta") >= 0 ? get("theta", 0) : get("theta_deg", 0) * kDeg;
    const double passive = get("passive", 0);
    if (passive != 0 && passive != 1) throw InputError(where, row_name + ": passive must be 0 (actuated) or 1 (passive)");
    row.actuated = passive == 0;
    const double angle_scale = row.type == JointType::kRevolute && column("lower") < 0 ? kDeg : 1.0;
    row.position_lower = column("lower") >= 0 ? get("lower", 0) : get("lower_deg", -Joint::kUnlimited) * angle_scale;
    row.position_upper = column("upper") >= 0 ? get("upper", 0) : get("upper_deg", Joint::kUnlimited) * angle_scale;
    if (!(row.position_lower <= row.position_upper)) {
      throw InputError(where, row_name + ": lower joint limit exceeds upper joint limit");
    }
    row.effort_limit = get("effort", Joint::kUnlimited);
    if (!(row.effort_limit > 0)) throw InputError(where, row_name + ": effort limit must be positive");
    if (column("mass") >= 0) {
      const double mass = get("mass", 0);
      if (!(mass > 0)) {
        std::ostringstream out;
        out << row_name << ": mass must be positive, got " << mass << " kg (drop the mass column for a massless arm)";
        throw InputError(where, out.str());
      }
      Eigen::Matrix3d I;
      I << get("ixx", 0), get("ixy", 0), get("ixz", 0), get("ixy", 0), get("iyy", 0), get("iyz", 0), get("ixz", 0),
          get("iyz", 0), get("izz", 0);
      row.inertia = Inertia(mass, Eigen::Vector3d(get("com_x", 0), get("com_y", 0), get("com_z", 0)), I);
      validateInertia(row.inertia, InputError(where, row_name).what());
    }
    result.push_back(row);
  }
  if (result.empty()) throw InputError(where, "DH table has no rows");
  return result;
}

std::vector<DhRow> readDhTableFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(InputLocation{path}, "cannot open DH table file");
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    line = line.substr(0, line.find('#'));
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string token; words >> token;) tokens.push_back(token);
    if (tokens.empty()) continue;
    if (columns.empty()) {
      columns = tokens;
      continue;
    }
    std::vector<double> values;
    for (const std::string& token : tokens) {
      const std::optional<double> value = parseNumber(token);
      if (!value) throw InputError(InputLocation{path, line_number}, "'" + token + "' is not a number");
      values.push_back(*value);
    }
    if (values.size() != columns.size()) {
      throw InputError(InputLocation{path, line_number},
                       expectedGot("number of values (one per column)", static_cast<long>(columns.size()),
                                   static_cast<long>(values.size())));
    }
    rows.push_back(values);
  }
  return dhRowsFromTable(columns, rows, InputLocation{path});
}

}  // namespace coopdyn
