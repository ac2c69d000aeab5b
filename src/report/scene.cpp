#include "coopdyn/report/scene.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "common/overloaded.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "json_text.hpp"

namespace coopdyn::report {

namespace {

// The samples drawn: at most kMaxSceneFrames, evenly spaced, the first and the last among them.
std::vector<std::size_t> frameSamples(std::size_t num_samples) {
  std::vector<std::size_t> picked;
  if (num_samples == 0) return picked;
  const std::size_t frames = std::min<std::size_t>(num_samples, kMaxSceneFrames);
  for (std::size_t f = 0; f < frames; ++f) {
    picked.push_back(frames == 1 ? 0 : (f * (num_samples - 1) + (frames - 1) / 2) / (frames - 1));
  }
  return picked;
}

void appendPoint(std::vector<double>& out, const Eigen::Vector3d& p) { out.insert(out.end(), {p.x(), p.y(), p.z()}); }

void appendPose(std::vector<double>& out, const Transform& X) {
  const Eigen::Quaterniond q(X.rotation());
  out.insert(out.end(), {X.translation().x(), X.translation().y(), X.translation().z(), q.x(), q.y(), q.z(), q.w()});
}

void appendArrow(std::vector<double>& out, const Eigen::Vector3d& at, const Eigen::Vector3d& vector) {
  appendPoint(out, at);
  appendPoint(out, vector);
}

// The solid box with the object's mass and rotational inertia (its diagonal in O's axes):
// I_xx = m (b² + c²) / 12 and the like give a² = 6 (I_yy + I_zz − I_xx) / m.
Eigen::Vector3d inertiaEquivalentBox(const RigidObject& object) {
  const Eigen::Vector3d d = object.inertia_C.diagonal();
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.05);
  if (object.mass <= 0) return size;
  for (int a = 0; a < 3; ++a) {
    const double squared = 6 * (d.sum() - 2 * d[a]) / object.mass;
    size[a] = std::max(std::sqrt(std::max(squared, 0.0)), 0.01);
  }
  return size;
}

const char* shapeName(VisualShape::Kind kind) {
  switch (kind) {
    case VisualShape::Kind::kBox: return "box";
    case VisualShape::Kind::kCylinder: return "cylinder";
    case VisualShape::Kind::kSphere: return "sphere";
  }
  return "box";
}

// One robot in the world at q: its tree (the base, every link origin, the end-effector) and its
// visual shapes, scene.chains[chain] and the bodies it adds to scene.bodies.
class ChainDrawer {
 public:
  ChainDrawer(const CooperatingRobot& robot, Scene& scene, std::size_t chain)
      : robot_(robot), scene_(scene), chain_(chain), data_(robot.model) {
    SceneChain& c = scene_.chains[chain_];
    c.name = robot.name;
    c.parent.push_back(-1);
    for (int i = 0; i < robot.model.nv(); ++i) c.parent.push_back(robot.model.joint(i).parent + 1);
    c.parent.push_back(robot.model.frame(robot.end_effector).link + 1);
    first_body_ = scene_.bodies.size();
    for (const VisualShape& visual : robot.model.visuals()) {
      scene_.bodies.push_back({robot.name + " " + shapeName(visual.kind), shapeName(visual.kind), visual.size, {}, robot.name});
    }
  }
  /// Appends a frame's points and visual poses; returns the end-effector's pose in the world.
  Transform draw(const Eigen::Ref<const Eigen::VectorXd>& q) {
    forwardKinematics(robot_.model, data_, q);
    std::vector<double>& points = scene_.chains[chain_].points;
    appendPoint(points, robot_.X_WB.translation());
    for (int i = 0; i < robot_.model.nv(); ++i) appendPoint(points, robot_.X_WB.transformPoint(data_.X_0L[i].translation()));
    const Transform X_WE = robot_.X_WB * updateFramePlacement(robot_.model, data_, robot_.end_effector);
    appendPoint(points, X_WE.translation());
    std::size_t body = first_body_;
    for (const VisualShape& visual : robot_.model.visuals()) {
      const Transform X_WL = visual.link < 0 ? robot_.X_WB : robot_.X_WB * data_.X_0L[static_cast<std::size_t>(visual.link)];
      appendPose(scene_.bodies[body++].poses, X_WL * visual.X_LV);
    }
    return X_WE;
  }

 private:
  const CooperatingRobot& robot_;
  Scene& scene_;
  std::size_t chain_;
  std::size_t first_body_ = 0;
  RobotData data_;
};

// Robots and object frame by frame, the grasp frames on the object, and force arrows at the
// end-effectors: what the cooperative kinds and the general contacts draw alike.
class CooperativeSceneBuilder {
 public:
  CooperativeSceneBuilder(const std::vector<const CooperatingRobot*>& robots, const RigidObject& object,
                          const std::vector<Transform>& X_OG, Scene& scene)
      : robots_(robots), object_(object), X_OG_(X_OG), scene_(scene) {
    scene_.chains.resize(robots.size());
    scene_.bodies.push_back({"object (the solid box of its mass and inertia)", "box", inertiaEquivalentBox(object), {}, ""});
    for (std::size_t i = 0; i < robots.size(); ++i) drawers_.emplace_back(*robots[i], scene_, i);
    for (std::size_t i = 0; i < X_OG.size(); ++i) scene_.triads.push_back({robots[i]->name + " grasp frame", 0.06, {}});
  }
  /// Adds one frame; returns the end-effector poses.
  std::vector<Transform> frame(double time, const Eigen::VectorXd& q, const Transform& X_WO) {
    std::vector<Transform> X_WE = drawRobots(time, q);
    placeObject(X_WO);
    return X_WE;
  }
  /// A frame's robots (place its object next); returns the end-effector poses.
  std::vector<Transform> drawRobots(double time, const Eigen::VectorXd& q) {
    scene_.times.push_back(time);
    std::vector<Transform> X_WE;
    int offset = 0;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const int n = robots_[i]->model.nv();
      X_WE.push_back(drawers_[i].draw(q.segment(offset, n)));
      offset += n;
    }
    return X_WE;
  }
  /// The frame's object and its grasp frames.
  void placeObject(const Transform& X_WO) {
    appendPose(scene_.bodies[0].poses, X_WO * Transform::Translation(object_.com_O));
    for (std::size_t i = 0; i < X_OG_.size(); ++i) appendPose(scene_.triads[i].poses, X_WO * X_OG_[i]);
  }
  SceneArrow& arrow(const std::string& name) {
    for (SceneArrow& a : scene_.arrows) {
      if (a.name == name) return a;
    }
    scene_.arrows.push_back({name, "N", {}});
    return scene_.arrows.back();
  }

 private:
  std::vector<const CooperatingRobot*> robots_;
  const RigidObject& object_;
  std::vector<Transform> X_OG_;
  Scene& scene_;
  std::vector<ChainDrawer> drawers_;
};

std::vector<const CooperatingRobot*> robotsOf(const CooperativeModel& model) {
  std::vector<const CooperatingRobot*> robots;
  for (int i = 0; i < model.numRobots(); ++i) robots.push_back(&model.robot(i));
  return robots;
}

std::vector<Transform> graspFrames(const CooperativeModel& model) {
  std::vector<Transform> X_OG;
  for (int i = 0; i < model.numRobots(); ++i) X_OG.push_back(model.grasp(i).X_OG);
  return X_OG;
}

// The arrows' scale: the largest force a fifth of the scene's extent (the robots' first frame).
void scaleArrows(Scene& scene) {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  for (const SceneChain& chain : scene.chains) {
    const std::size_t per_frame = 3 * chain.parent.size();
    for (std::size_t k = 0; k + 2 < std::min(per_frame, chain.points.size()); k += 3) {
      const Eigen::Vector3d p(chain.points[k], chain.points[k + 1], chain.points[k + 2]);
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  for (const SceneBody& body : scene.bodies) {
    if (body.poses.size() < 7) continue;
    const Eigen::Vector3d p(body.poses[0], body.poses[1], body.poses[2]);
    low = low.cwiseMin(p - body.size / 2);
    high = high.cwiseMax(p + body.size / 2);
  }
  const double extent = (high - low).allFinite() ? std::max((high - low).norm(), 0.1) : 1.0;
  double largest = 0;
  for (const SceneArrow& arrow : scene.arrows) {
    for (std::size_t k = 0; k + 6 <= arrow.data.size(); k += 6) {
      largest = std::max(largest, Eigen::Vector3d(arrow.data[k + 3], arrow.data[k + 4], arrow.data[k + 5]).norm());
    }
  }
  scene.metres_per_newton = largest > 0 ? extent / 5 / largest : 0;
}

// Against gravity; z without gravity.
Eigen::Vector3d upAgainst(const Eigen::Vector3d& gravity) {
  return gravity.norm() > 0 ? Eigen::Vector3d(-gravity.normalized()) : Eigen::Vector3d::UnitZ();
}

ScenePath objectPath(const std::string& name, const std::vector<Transform>& X_WO, const RigidObject& object) {
  ScenePath path{name, {}};
  for (const Transform& X : X_WO) appendPoint(path.points, X.transformPoint(object.com_O));
  return path;
}

Scene cooperativeScene(const CooperativeModel& model, const SimulationResult& result, Scene scene = {}) {
  scene.up = upAgainst(model.gravity());
  CooperativeSceneBuilder builder(robotsOf(model), model.object(), graspFrames(model), scene);
  for (std::size_t k : frameSamples(result.samples.size())) {
    const SimulationSample& s = result.samples[k];
    const std::vector<Transform> X_WE = builder.frame(s.time, s.state.q, s.state.X_WO);
    for (int i = 0; i < model.numRobots(); ++i) {
      const Eigen::Vector3d at = (s.state.X_WO * model.grasp(i).X_OG).translation();
      const std::string& name = model.robot(i).name;
      appendArrow(builder.arrow(name + " contact force on the object").data, at,
                  s.contact_wrench[static_cast<std::size_t>(i)].linear());
      appendArrow(builder.arrow(name + " internal force").data, at, s.internal.internal_force[static_cast<std::size_t>(i)]);
    }
  }
  scaleArrows(scene);
  return scene;
}

}  // namespace

Scene simulationScene(const io::Scenario& scenario, const SimulationResult& result) {
  return cooperativeScene(scenario.model(), result);
}

Scene controlScene(const io::Scenario& scenario, const ControlRun& run) {
  Scene scene;
  std::vector<Transform> reference;
  for (std::size_t k : frameSamples(run.samples.size())) reference.push_back(run.samples[k].reference.X_WO);
  scene.paths.push_back(objectPath("object reference path", reference, scenario.model().object()));
  return cooperativeScene(scenario.model(), run.loop.plant, std::move(scene));
}

Scene loadDistributionScene(const io::Scenario& scenario, const LoadDistributionRun& run) {
  const CooperativeModel& model = scenario.model();
  Scene scene;
  scene.up = upAgainst(model.gravity());
  CooperativeSceneBuilder builder(robotsOf(model), model.object(), graspFrames(model), scene);
  std::vector<Transform> X_WO;
  for (std::size_t k : frameSamples(run.time.size())) {
    // The object where the first robot's grasp holds it: X_WO = X_WE X_OG⁻¹ (E = G on a closed chain).
    const std::vector<Transform> X_WE = builder.drawRobots(run.time[k], run.q[k]);
    X_WO.push_back(X_WE[0] * model.grasp(0).X_OG.inverse());
    builder.placeObject(X_WO.back());
  }
  scene.paths.push_back(objectPath("object path", X_WO, model.object()));
  return scene;
}

Scene generalContactScene(const io::GeneralContactScenario& scenario, const GeneralContactRun& run) {
  const GeneralContactModel& model = scenario.task.model;
  std::vector<const CooperatingRobot*> robots;
  for (int i = 0; i < model.numRobots(); ++i) robots.push_back(&model.robot(i));
  Scene scene;
  scene.up = upAgainst(model.gravity());
  std::vector<Transform> reference;
  std::vector<ScenePath> tool_paths;
  for (int i = 0; i < model.numRobots(); ++i) {
    if (model.contact(i).kind == TaskContact::Kind::kSliding) tool_paths.push_back({model.robot(i).name + " tool path", {}});
  }
  CooperativeSceneBuilder builder(robots, model.object(), {}, scene);
  for (std::size_t k : frameSamples(run.plant.samples.size())) {
    const GeneralContactSample& s = run.plant.samples[k];
    const std::vector<Transform> X_WE = builder.frame(s.time, s.state.q, s.state.task.X_WO);
    std::size_t sliding = 0;
    for (int i = 0; i < model.numRobots(); ++i) {
      const Eigen::Vector3d force = s.F.segment<3>(model.componentOffset(i));
      appendArrow(builder.arrow(model.robot(i).name + " force on the workpiece").data, X_WE[i].translation(), force);
      if (model.contact(i).kind == TaskContact::Kind::kSliding) appendPoint(tool_paths[sliding++].points, X_WE[i].translation());
    }
    reference.push_back(objectReferenceAt(scenario.task, s.time));
  }
  scene.paths.push_back(objectPath("workpiece reference path", reference, model.object()));
  for (ScenePath& path : tool_paths) scene.paths.push_back(std::move(path));
  scaleArrows(scene);
  return scene;
}

Scene mobileLiftScene(const io::MobileLiftScenario& scenario, const MobileLiftResult& result) {
  // The paper's plane (x forward, y up) is the world's x–z plane.
  const LinkedRobotChain& chain = scenario.task.chain;
  auto world = [](double x, double y) { return Eigen::Vector3d(x, 0, y); };
  Scene scene;
  scene.times.push_back(0);
  for (int i = 0; i < chain.numRobots(); ++i) {
    const MobileRobotBody& body = chain.robot(i);
    const double x = chain.robotPosition(i), l = body.half_length, h = body.half_height;
    scene.bodies.push_back({body.name, "box", Eigen::Vector3d(2 * l, l, 2 * h), {}, ""});
    appendPose(scene.bodies.back().poses, Transform::Translation(world(x, h)));
    scene.paths.push_back({body.name + " footprint (tipping: the ground force must meet it)", {}});
    appendPoint(scene.paths.back().points, world(x - l, 0));
    appendPoint(scene.paths.back().points, world(x + l, 0));

    const RobotContactDemand& d = result.demands[static_cast<std::size_t>(i)];
    double contact_x = x;
    if (body.contact == GroundContact::kRearCorner) contact_x = x - l;
    if (body.contact == GroundContact::kFrontCorner) contact_x = x + l;
    // The centre of pressure of a standing robot: M = d F_y about O, d = tp l.
    if (d.tipping_fraction) contact_x += *d.tipping_fraction * l;
    scene.arrows.push_back({body.name + " ground force", "N", {}});
    appendArrow(scene.arrows.back().data, world(contact_x, 0), world(d.traction, d.normal));

    const std::optional<double>& available = scenario.task.friction_available[static_cast<std::size_t>(i)];
    const double mu = available ? *available : d.friction_required;
    SceneCone cone;
    cone.name = body.name + (available ? " friction cone (μ available " : " friction cone (μ required ") +
                detail::formatShort(mu) + ")";
    cone.apex = world(contact_x, 0);
    cone.axis = Eigen::Vector3d::UnitZ();
    cone.half_angle = std::atan(std::isfinite(mu) ? mu : 10.0);
    cone.height = 1.5 * h;
    cone.planar = true;
    scene.cones.push_back(cone);
  }
  SceneChain links;
  links.name = "links";
  for (int k = 0; k + 1 < chain.numRobots(); ++k) {
    const RobotLink& link = chain.link(k);
    const Eigen::Vector2d rear(chain.robotPosition(k), chain.robot(k).half_height);
    const Eigen::Vector2d front(chain.robotPosition(k + 1), chain.robot(k + 1).half_height);
    links.parent.push_back(-1);
    links.parent.push_back(static_cast<int>(links.parent.size()) - 1);
    appendPoint(links.points, world((rear + link.rear_hinge).x(), (rear + link.rear_hinge).y()));
    appendPoint(links.points, world((front + link.front_hinge).x(), (front + link.front_hinge).y()));
  }
  scene.chains.push_back(std::move(links));
  scaleArrows(scene);
  return scene;
}

std::string sceneJson(const Scene& scene) {
  using detail::JsonWriter;
  JsonWriter json;
  json.beginObject();
  json.key("times").numbers(scene.times);
  json.key("metres_per_newton").number(scene.metres_per_newton);
  json.key("up").numbers({scene.up.x(), scene.up.y(), scene.up.z()});
  json.key("chains").beginArray();
  for (const SceneChain& c : scene.chains) {
    json.beginObject().key("name").string(c.name).key("parent").integers(c.parent).key("points").numbers(c.points).endObject();
  }
  json.endArray();
  json.key("bodies").beginArray();
  for (const SceneBody& b : scene.bodies) {
    json.beginObject().key("name").string(b.name).key("shape").string(b.shape).key("group").string(b.group);
    json.key("size").numbers({b.size.x(), b.size.y(), b.size.z()}).key("poses").numbers(b.poses).endObject();
  }
  json.endArray();
  json.key("triads").beginArray();
  for (const SceneTriad& t : scene.triads) {
    json.beginObject().key("name").string(t.name).key("length").number(t.length).key("poses").numbers(t.poses).endObject();
  }
  json.endArray();
  json.key("arrows").beginArray();
  for (const SceneArrow& a : scene.arrows) {
    json.beginObject().key("name").string(a.name).key("unit").string(a.unit).key("data").numbers(a.data).endObject();
  }
  json.endArray();
  json.key("paths").beginArray();
  for (const ScenePath& p : scene.paths) json.beginObject().key("name").string(p.name).key("points").numbers(p.points).endObject();
  json.endArray();
  json.key("cones").beginArray();
  for (const SceneCone& c : scene.cones) {
    json.beginObject().key("name").string(c.name).key("apex").numbers({c.apex.x(), c.apex.y(), c.apex.z()});
    json.key("axis").numbers({c.axis.x(), c.axis.y(), c.axis.z()}).key("half_angle_rad").number(c.half_angle);
    json.key("height").number(c.height).key("planar").boolean(c.planar).endObject();
  }
  json.endArray();
  json.endObject();
  return json.text();
}

Scene sceneOf(const io::ScenarioRun& run) {
  const io::ScenarioFile& file = run.scenario();
  const io::Scenario* cooperative = file.cooperative();
  return std::visit(
      coopdyn::detail::Overloaded{[&](const SimulationRun& r) { return simulationScene(*cooperative, r.result); },
                 [&](const ControlRun& r) { return controlScene(*cooperative, r); },
                 [&](const LoadDistributionRun& r) { return loadDistributionScene(*cooperative, r); },
                 [&](const MobileLiftResult& r) { return mobileLiftScene(std::get<io::MobileLiftScenario>(file.description), r); },
                 [&](const GeneralContactRun& r) {
                   return generalContactScene(std::get<io::GeneralContactScenario>(file.description), r);
                 }},
      run.result());
}

}  // namespace coopdyn::report
