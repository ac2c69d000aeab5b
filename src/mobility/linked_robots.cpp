#include "coopdyn/mobility/linked_robots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/distribution/dense_qp.hpp"

namespace coopdyn {

namespace {

Eigen::Vector3d planar(const Eigen::Vector2d& p) { return {p.x(), p.y(), 0}; }

// A box 2l × 2h (depth 2l, which planar motion never sees) about its centre.
Eigen::Matrix3d boxInertia(double m, double l, double h) {
  const double a = 2 * l, b = 2 * h, c = 2 * l;
  return Eigen::Vector3d(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12).asDiagonal();
}

Joint hingeJoint(const std::string& name, JointType type, int parent, const Eigen::Vector3d& at) {
  Joint joint;
  joint.name = name;
  joint.type = type;
  joint.parent = parent;
  joint.X_PJ = Transform::Translation(at);
  return joint;
}

// Robot i's contact point relative to its centre.
Eigen::Vector2d contactPoint(const MobileRobotBody& body) {
  switch (body.contact) {
    case GroundContact::kFull:
      return {0, -body.half_height};
    case GroundContact::kRearCorner:
      return {-body.half_length, -body.half_height};
    case GroundContact::kFrontCorner:
      return {body.half_length, -body.half_height};
  }
  return Eigen::Vector2d::Zero();
}

}  // namespace

const char* groundContactName(GroundContact contact) {
  switch (contact) {
    case GroundContact::kFull:
      return "full";
    case GroundContact::kRearCorner:
      return "rear_corner";
    case GroundContact::kFrontCorner:
      return "front_corner";
  }
  return "?";
}

GroundContact groundContactFromName(const std::string& name) {
  for (GroundContact c : {GroundContact::kFull, GroundContact::kRearCorner, GroundContact::kFrontCorner}) {
    if (name == groundContactName(c)) return c;
  }
  throw InputError("unknown ground contact '" + name + "': expected full, rear_corner or front_corner");
}

LinkedRobotChain::LinkedRobotChain(std::vector<MobileRobotBody> robots, std::vector<RobotLink> links, double gravity)
    : robots_(std::move(robots)), links_(std::move(links)), gravity_(gravity) {
  const int L = numRobots();
  if (L < 2) throw InputError("a chain of linked robots needs at least two robots, got " + std::to_string(L));
  if (static_cast<int>(links_.size()) != L - 1) {
    throw InputError(expectedGot("links (one between each pair of neighbours)", L - 1, static_cast<long>(links_.size())));
  }
  if (!(gravity_ > 0) || !std::isfinite(gravity_)) throw InputError("gravity must be > 0, got " + formatNumber(gravity_));
  for (const auto& r : robots_) {
    for (const auto& [value, what] : {std::pair{r.mass, "mass"}, {r.half_length, "half_length"}, {r.half_height, "half_height"}}) {
      if (!(value > 0) || !std::isfinite(value)) {
        throw InputError("robot '" + r.name + "': " + what + " must be > 0, got " + formatNumber(value));
      }
    }
  }
  // Lay the chain out level on the ground, from robot 0 at x = 0.
  x_centre_.assign(static_cast<std::size_t>(L), 0.0);
  for (int k = 0; k + 1 < L; ++k) {
    const RobotLink& link = links_[static_cast<std::size_t>(k)];
    const MobileRobotBody& rear = robots_[static_cast<std::size_t>(k)];
    const MobileRobotBody& front = robots_[static_cast<std::size_t>(k + 1)];
    for (const auto& [hinge, body] : {std::pair{link.rear_hinge, rear}, {link.front_hinge, front}}) {
      if (!hinge.allFinite() || hinge.norm() > 2 * (body.half_length + body.half_height)) {
        throw InputError("link " + std::to_string(k + 1) + ": its hinge on robot '" + body.name +
                         "' is out of the body's reach (" + formatNumber(hinge.x()) + ", " + formatNumber(hinge.y()) + ") m");
      }
    }
    const double rise = (front.half_height + link.front_hinge.y()) - (rear.half_height + link.rear_hinge.y());
    if (!(link.length > std::abs(rise))) {
      throw InputError("link " + std::to_string(k + 1) + " between '" + rear.name + "' and '" + front.name + "' is " +
                       formatNumber(link.length) + " m long but its hinges are " + formatNumber(std::abs(rise)) +
                       " m apart in height: the links do not meet with both robots on the ground");
    }
    const double run = std::sqrt(link.length * link.length - rise * rise);
    x_centre_[static_cast<std::size_t>(k + 1)] =
        x_centre_[static_cast<std::size_t>(k)] + link.rear_hinge.x() + run - link.front_hinge.x();
    slope_.push_back(rise / run);
  }
  // The articulated object: robot 0's p-robot coordinates x, y, θ at its bottom centre O, then
  // per link a hinge on the rear robot, the massless link, a hinge on the front robot.
  RobotModelBuilder builder("linked robots");
  builder.setGravity(Eigen::Vector3d(0, -gravity_, 0));
  const int slide_x = builder.addLink("slide_x", hingeJoint("x", JointType::kPrismatic, -1, Eigen::Vector3d::Zero()),
                                      Eigen::Vector3d::UnitX(), Inertia::Zero());
  const int slide_y = builder.addLink("slide_y", hingeJoint("y", JointType::kPrismatic, slide_x, Eigen::Vector3d::Zero()),
                                      Eigen::Vector3d::UnitY(), Inertia::Zero());
  const MobileRobotBody& first = robots_.front();
  int body = builder.addLink(first.name, hingeJoint("theta", JointType::kRevolute, slide_y, Eigen::Vector3d::Zero()),
                             Eigen::Vector3d::UnitZ(),
                             Inertia(first.mass, Eigen::Vector3d(0, first.half_height, 0),
                                     boxInertia(first.mass, first.half_length, first.half_height)));
  // Robot i's centre in its body frame: robot 0's frame is at O, the others' at their rear link's hinge.
  std::vector<Eigen::Vector2d> centre_in_frame = {Eigen::Vector2d(0, first.half_height)};
  std::vector<int> body_link = {body};
  q_ = Eigen::VectorXd::Zero(3 + 2 * (L - 1));
  for (int k = 0; k + 1 < L; ++k) {
    const RobotLink& link = links_[static_cast<std::size_t>(k)];
    const MobileRobotBody& front = robots_[static_cast<std::size_t>(k + 1)];
    const Eigen::Vector2d at = centre_in_frame.back() + link.rear_hinge;
    const std::string name = "link" + std::to_string(k + 1);
    const int bar = builder.addLink(name, hingeJoint(name + "_rear", JointType::kRevolute, body, planar(at)),
                                    Eigen::Vector3d::UnitZ(), Inertia::Zero());
    body = builder.addLink(front.name,
                           hingeJoint(name + "_front", JointType::kRevolute, bar, Eigen::Vector3d(link.length, 0, 0)),
                           Eigen::Vector3d::UnitZ(),
                           Inertia(front.mass, planar(-link.front_hinge),
                                   boxInertia(front.mass, front.half_length, front.half_height)));
    centre_in_frame.push_back(-link.front_hinge);
    body_link.push_back(body);
    const double angle = std::atan(slope_[static_cast<std::size_t>(k)]);
    q_[3 + 2 * k] = angle;       // the link rises at its slope from the level rear robot
    q_[3 + 2 * k + 1] = -angle;  // and the front robot stays level
  }
  for (int i = 0; i < L; ++i) {
    const Eigen::Vector2d point = centre_in_frame[static_cast<std::size_t>(i)] + contactPoint(robot(i));
    contact_frame_.push_back(builder.addFrame(robot(i).name + "_contact", body_link[static_cast<std::size_t>(i)],
                                              Transform::Translation(planar(point))));
    contact_offset_.push_back(num_contact_);
    num_contact_ += contactDimension(i);
  }
  object_.emplace(std::move(builder).build());
}

double LinkedRobotChain::linkSlope(int k) const { return slope_[static_cast<std::size_t>(k)]; }

ContactForceFamily contactForceFamily(const LinkedRobotChain& chain, double acceleration) {
  const RobotModel& model = chain.articulatedObject();
  RobotData data(model);
  const Eigen::VectorXd& q = chain.liftOffConfiguration();
  const int n = model.nv(), K = chain.numContactComponents();
  ContactForceFamily family;
  family.Jc = Eigen::MatrixXd::Zero(K, n);
  forwardKinematics(model, data, q);
  for (int i = 0; i < chain.numRobots(); ++i) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
    frameJacobian(model, data, chain.contactFrame(i), ReferenceFrame::kBase, J);
    const int c = chain.contactOffset(i);
    family.Jc.row(c) = J.row(0);
    family.Jc.row(c + 1) = J.row(1);
    if (chain.contactDimension(i) == 3) family.Jc.row(c + 2) = J.row(5);
  }
  // Σ J_cᵀ f_c = M q̈ + C q̇ + g with every body translating forward at `acceleration`.
  Eigen::VectorXd ddq = Eigen::VectorXd::Zero(n);
  ddq[0] = acceleration;
  const Eigen::VectorXd b = rnea(model, data, q, Eigen::VectorXd::Zero(n), ddq);
  const Eigen::MatrixXd Jct = family.Jc.transpose();
  static_cast<AffineFamily&>(family) = affineFamily(Jct, b);
  if (!family.solvesExactly(b)) {
    throw InputError("the chain cannot be lifted: no ground forces at its contacts balance it (the hinges leave a "
                     "body free to swing; residual " + formatNumber(family.residual) + ")");
  }
  return family;
}

std::vector<RobotContactDemand> contactDemands(const LinkedRobotChain& chain, const Eigen::VectorXd& f) {
  COOPDYN_DEMAND(f.size() == chain.numContactComponents(),
                 expectedGot("contact forces (size)", chain.numContactComponents(), f.size()));
  std::vector<RobotContactDemand> demands;
  for (int i = 0; i < chain.numRobots(); ++i) {
    const int c = chain.contactOffset(i);
    RobotContactDemand d;
    d.traction = f[c];
    d.normal = f[c + 1];
    d.friction_required = d.normal > 0 ? std::abs(d.traction) / d.normal : std::numeric_limits<double>::infinity();
    if (chain.contactDimension(i) == 3) {
      d.moment = f[c + 2];
      d.tipping_fraction = d.normal > 0 ? d.moment / (chain.robot(i).half_length * d.normal)
                                        : std::numeric_limits<double>::infinity();
    }
    demands.push_back(d);
  }
  return demands;
}

std::vector<int> standingRobots(const LinkedRobotChain& chain) {
  std::vector<int> standing;
  for (int i = 0; i < chain.numRobots(); ++i) {
    if (chain.robot(i).contact == GroundContact::kFull) standing.push_back(i);
  }
  return standing;
}

Eigen::VectorXd tractionShares(const LinkedRobotChain& chain, const Eigen::VectorXd& f) {
  const std::vector<int> full = standingRobots(chain);
  Eigen::VectorXd shares(static_cast<Eigen::Index>(full.size()));
  double total = 0;
  for (const int i : full) total += f[chain.contactOffset(i)];
  for (std::size_t k = 0; k < full.size(); ++k) shares[static_cast<Eigen::Index>(k)] = f[chain.contactOffset(full[k])] / total;
  return shares;
}

Eigen::VectorXd forcesForShares(const LinkedRobotChain& chain, const ContactForceFamily& family,
                                const Eigen::VectorXd& shares) {
  const std::vector<int> full = standingRobots(chain);
  COOPDYN_DEMAND(shares.size() == static_cast<Eigen::Index>(full.size()),
                 expectedGot("traction shares (one per robot in full contact)", static_cast<long>(full.size()), shares.size()));
  double total = 0;
  for (const int i : full) total += family.particular[chain.contactOffset(i)];
  // F_x,i(y) = f₀,i + N_i y = s_i · total (the total is the same for every member).
  Eigen::MatrixXd B(static_cast<Eigen::Index>(full.size()), family.null_space.cols());
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(full.size()));
  for (std::size_t k = 0; k < full.size(); ++k) {
    const int row = chain.contactOffset(full[k]);
    if (B.cols() > 0) B.row(static_cast<Eigen::Index>(k)) = family.null_space.row(row);
    rhs[static_cast<Eigen::Index>(k)] = shares[static_cast<Eigen::Index>(k)] * total - family.particular[row];
  }
  const Eigen::VectorXd y = B.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(rhs);
  // Rounding scales with the family's forces, which a heavy robot makes far larger than the traction.
  const double scale = std::max({1.0, std::abs(total), family.particular.cwiseAbs().maxCoeff()});
  COOPDYN_DEMAND((B * y - rhs).norm() <= 1e-9 * scale, "these traction shares are not reachable");
  return family.particular + family.null_space * y;
}

FrictionOptimum minimiseFrictionRequirement(const LinkedRobotChain& chain, const ContactForceFamily& family) {
  const int r = static_cast<int>(family.null_space.cols());
  const Eigen::VectorXd& f0 = family.particular;
  const Eigen::MatrixXd& N = family.null_space;
  FrictionOptimum optimum;
  // Robots whose forces the family changes: only their friction enters the objective.
  std::vector<bool> varies(static_cast<std::size_t>(chain.numRobots()), false);
  for (int i = 0; i < chain.numRobots(); ++i) {
    varies[static_cast<std::size_t>(i)] =
        r > 0 && N.middleRows(chain.contactOffset(i), chain.contactDimension(i)).norm() > 1e-12;
  }
  // Constraints C y ≥ c at friction μ: per robot F_y ≥ 0; μ F_y ∓ F_x ≥ 0 (varying robots);
  // l F_y ∓ M ≥ 0 (full contacts). Each component is f₀ + N y.
  const int rows = 5 * chain.numRobots();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(rows, std::max(r, 1));
  Eigen::VectorXd c = Eigen::VectorXd::Zero(rows);
  int m = 0;
  auto addRow = [&](const Eigen::RowVectorXd& n_row, double f_value) {
    if (r > 0) C.row(m).head(r) = n_row;
    c[m] = -f_value;
    ++m;
  };
  // Row k of N (empty without redundancy: a K × 0 matrix has no rows to take).
  auto nullRow = [&](int k) { return r > 0 ? Eigen::RowVectorXd(N.row(k)) : Eigen::RowVectorXd(); };
  auto build = [&](double mu) {
    m = 0;
    for (int i = 0; i < chain.numRobots(); ++i) {
      const int o = chain.contactOffset(i);
      const Eigen::RowVectorXd Nx = nullRow(o), Ny = nullRow(o + 1);
      addRow(Ny, f0[o + 1]);
      if (varies[static_cast<std::size_t>(i)]) {
        addRow(mu * Ny - Nx, mu * f0[o + 1] - f0[o]);
        addRow(mu * Ny + Nx, mu * f0[o + 1] + f0[o]);
      }
      if (chain.contactDimension(i) == 3) {
        const double l = chain.robot(i).half_length;
        const Eigen::RowVectorXd Nm = nullRow(o + 2);
        addRow(l * Ny - Nm, l * f0[o + 1] - f0[o + 2]);
        addRow(l * Ny + Nm, l * f0[o + 1] + f0[o + 2]);
      }
    }
  };
  const int n = std::max(r, 1);
  DenseQpSolver qp(n, 0, rows);
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  const Eigen::MatrixXd E(0, n);
  const Eigen::VectorXd e(0);
  auto feasible = [&](double mu, Eigen::VectorXd* forces) {
    build(mu);
    const auto result = qp.solve(H, g, E, e, C.topRows(m), c.head(m));
    if (result.status != DenseQpSolver::Status::kOptimal) return false;
    if (forces) *forces = r > 0 ? Eigen::VectorXd(f0 + N * qp.x().head(r)) : f0;
    return true;
  };
  double hi = 1e6;
  if (!feasible(hi, &optimum.forces)) {
    optimum.infeasibility = "no distribution keeps every robot on the ground within its tipping cone";
    return optimum;
  }
  double lo = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * std::max(1.0, hi); ++it) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid, nullptr) ? hi : lo) = mid;
  }
  feasible(hi, &optimum.forces);
  optimum.feasible = true;
  optimum.max_friction = 0;
  const auto demands = contactDemands(chain, optimum.forces);
  for (int i = 0; i < chain.numRobots(); ++i) {
    if (varies[static_cast<std::size_t>(i)] || r == 0) {
      optimum.max_friction = std::max(optimum.max_friction, demands[static_cast<std::size_t>(i)].friction_required);
    }
  }
  return optimum;
}

namespace {

// The two full-contact robots of a one-share family.
std::pair<int, int> sharedRobots(const LinkedRobotChain& chain, const ContactForceFamily& family) {
  const std::vector<int> full = standingRobots(chain);
  if (full.size() != 2 || family.null_space.cols() != 1) {
    throw ContractError("a traction-share sweep needs exactly two robots in full contact (one free share); this chain "
                        "has " + std::to_string(full.size()));
  }
  return {full[0], full[1]};
}

Eigen::VectorXd forcesAtShare(const LinkedRobotChain& chain, const ContactForceFamily& family, double s) {
  Eigen::VectorXd shares(2);
  shares << s, 1 - s;
  return forcesForShares(chain, family, shares);
}

template <typename F>
double bisect(F f, double lo, double hi) {
  double f_lo = f(lo);
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double f_mid = f(mid);
    if ((f_mid > 0) == (f_lo > 0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::vector<ShareSample> shareSweep(const LinkedRobotChain& chain, const ContactForceFamily& family, double from,
                                    double to, int steps) {
  sharedRobots(chain, family);
  COOPDYN_DEMAND(steps >= 2, "a sweep needs at least two samples");
  std::vector<ShareSample> sweep;
  for (int k = 0; k < steps; ++k) {
    ShareSample sample;
    sample.share = from + (to - from) * k / (steps - 1);
    sample.forces = forcesAtShare(chain, family, sample.share);
    sample.demands = contactDemands(chain, sample.forces);
    sweep.push_back(std::move(sample));
  }
  return sweep;
}

double equalFrictionShare(const LinkedRobotChain& chain, const ContactForceFamily& family) {
  const std::pair<int, int> robots = sharedRobots(chain, family);
  auto difference = [&](double s) {
    const auto d = contactDemands(chain, forcesAtShare(chain, family, s));
    return d[static_cast<std::size_t>(robots.first)].friction_required -
           d[static_cast<std::size_t>(robots.second)].friction_required;
  };
  return bisect(difference, 0.0, 1.0);
}

std::vector<std::pair<int, double>> tippingLimitShares(const LinkedRobotChain& chain, const ContactForceFamily& family) {
  sharedRobots(chain, family);
  std::vector<std::pair<int, double>> limits;
  constexpr int kScan = 1000;
  for (int i = 0; i < chain.numRobots(); ++i) {
    if (chain.contactDimension(i) != 3) continue;
    auto excess = [&](double s) {
      const auto d = contactDemands(chain, forcesAtShare(chain, family, s))[static_cast<std::size_t>(i)];
      return std::abs(*d.tipping_fraction) - 1.0;
    };
    for (int k = 0; k < kScan; ++k) {
      const double s0 = static_cast<double>(k) / kScan, s1 = static_cast<double>(k + 1) / kScan;
      if ((excess(s0) > 0) != (excess(s1) > 0)) limits.emplace_back(i, bisect(excess, s0, s1));
    }
  }
  return limits;
}

double accelerationForTractionRatio(const LinkedRobotChain& chain, double ratio) {
  COOPDYN_DEMAND(chain.numRobots() == 2, "a traction ratio is defined for two robots");
  if (!(ratio > 0)) throw InputError("the traction ratio must be > 0, got " + formatNumber(ratio));
  auto excess = [&](double a) {
    const Eigen::VectorXd f = contactForceFamily(chain, a).particular;
    return std::abs(f[chain.contactOffset(1)]) - ratio * std::abs(f[chain.contactOffset(0)]);
  };
  const double g = chain.gravity();
  if ((excess(-0.99 * g) > 0) == (excess(0.99 * g) > 0)) {
    throw InputError("no forward acceleration within ±g gives the traction ratio " + formatNumber(ratio));
  }
  return bisect(excess, -0.99 * g, 0.99 * g);
}

namespace {

// The lift under one family of contact forces: the unique forces of a chain without redundancy,
// or the friction optimum of one with, and why not when no robot may leave the ground.
DynamicLift liftUnder(const LinkedRobotChain& chain, const ContactForceFamily& family) {
  DynamicLift lift;
  lift.forces = family.particular;
  lift.on_ground = true;
  if (family.null_space.cols() > 0) {
    const FrictionOptimum optimum = minimiseFrictionRequirement(chain, family);
    lift.on_ground = optimum.feasible;
    if (optimum.feasible) lift.forces = optimum.forces;
    else lift.infeasibility = optimum.infeasibility.empty() ? "no contact forces keep every robot on the ground"
                                                            : optimum.infeasibility;
  }
  lift.demands = contactDemands(chain, lift.forces);
  // The unique forces, or an optimum that only just touches: every normal force must push.
  if (lift.on_ground) {
    const auto least = std::min_element(lift.demands.begin(), lift.demands.end(),
                                        [](const RobotContactDemand& a, const RobotContactDemand& b) { return a.normal < b.normal; });
    lift.on_ground = least->normal_positive();
    if (!lift.on_ground) {
      lift.leaving_robot = static_cast<int>(least - lift.demands.begin());
      lift.infeasibility = "robot '" + chain.robot(lift.leaving_robot).name +
                           "' would leave the ground (its normal force would be " + formatNumber(least->normal) + " N)";
    }
  }
  return lift;
}

}  // namespace

Eigen::VectorXd liftForces(const LinkedRobotChain& chain, const ContactForceFamily& family) {
  const DynamicLift lift = liftUnder(chain, family);
  if (!lift.on_ground) throw InfeasibleError("the chain cannot be lifted: " + lift.infeasibility);
  return lift.forces;
}

DynamicLift dynamicLift(const LinkedRobotChain& chain, double acceleration) {
  DynamicLift lift = liftUnder(chain, contactForceFamily(chain, acceleration));
  lift.acceleration = acceleration;
  return lift;
}

LiftOff liftOff(const LinkedRobotChain& chain, double on_ground, double off_ground) {
  auto holds = [&](double a) { return dynamicLift(chain, a).on_ground ? 1.0 : -1.0; };
  COOPDYN_DEMAND(holds(on_ground) > 0 && holds(off_ground) < 0,
                 "liftOff: the interval must start on the ground and end off it");
  const double tolerance = 1e-9 * std::abs(off_ground - on_ground);
  double lo = on_ground, hi = off_ground;
  while (std::abs(hi - lo) > tolerance) {
    const double mid = 0.5 * (lo + hi);
    (holds(mid) > 0 ? lo : hi) = mid;
  }
  return {0.5 * (lo + hi), dynamicLift(chain, hi).leaving_robot};
}

}  // namespace coopdyn
