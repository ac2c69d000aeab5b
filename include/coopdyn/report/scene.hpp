// What the HTML report's 3D view draws of a run: the robots as their kinematic trees, the object,
// the grasp frames, force arrows scaled in newtons, paths and cones, at a few hundred frames of
// the run. Built from a run's results and its model (forward kinematics), written into an output
// folder as scene.json, so that `coopdyn report` needs neither the scenario nor the model.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopdyn/io/general_contact_scenario.hpp"
#include "coopdyn/io/mobile_lift.hpp"
#include "coopdyn/io/scenario.hpp"
#include "coopdyn/io/scenario_run.hpp"
#include "coopdyn/task/control_task.hpp"
#include "coopdyn/task/load_distribution_task.hpp"
#include "coopdyn/task/simulation_task.hpp"

namespace coopdyn::report {

/// A robot drawn as its kinematic tree: points (the base, every link origin, the end-effector)
/// joined to their parents by rods; its URDF visual shapes, where it has any, are SceneBodies.
struct SceneChain {
  std::string name;
  std::vector<int> parent;     ///< P: the point each point hangs from; -1 for the base
  std::vector<double> points;  ///< F × P × 3: world positions (m), frame by frame
};

/// A rigid body drawn as a solid: the object (the box of its mass and inertia), a mobile robot, a
/// URDF link's visual shape.
struct SceneBody {
  std::string name;
  std::string shape = "box";                       ///< "box", "cylinder" (axis z) or "sphere"
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< m: a box's edge lengths; a cylinder's radius, radius, length; a sphere's radius ×3
  std::vector<double> poses;                       ///< F × 7: position (m), quaternion x y z w
  std::string group;                               ///< the robot it belongs to (drawn in its colour); empty for none
};

/// A frame drawn as three axes (a grasp frame).
struct SceneTriad {
  std::string name;
  double length = 0.05;        ///< m
  std::vector<double> poses;   ///< F × 7, as SceneBox
};

/// A force drawn as an arrow from its point of application, `metres_per_unit` long per newton.
struct SceneArrow {
  std::string name;
  std::string unit = "N";
  std::vector<double> data;  ///< F × 6: point (m), vector (in `unit`)
};

/// A polyline, the same in every frame (a reference path, a footprint).
struct ScenePath {
  std::string name;
  std::vector<double> points;  ///< n × 3 (m)
};

/// A cone of force directions with its apex at a point (a friction cone), drawn `height` long.
struct SceneCone {
  std::string name;
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, towards the inside of the cone
  double half_angle = 0;                            ///< rad
  double height = 0;                                ///< m
  bool planar = false;                              ///< drawn as a wedge in the x–z plane
};

struct Scene {
  std::vector<double> times;  ///< F: s
  std::vector<SceneChain> chains;
  std::vector<SceneBody> bodies;
  std::vector<SceneTriad> triads;
  std::vector<SceneArrow> arrows;
  std::vector<ScenePath> paths;
  std::vector<SceneCone> cones;
  double metres_per_newton = 0;  ///< the arrows' scale: the largest force is a fifth of the scene's size
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  ///< against gravity (unit): the view's vertical and the ground's normal
};

/// At most this many frames of a run are drawn (evenly spaced samples, the last always among them).
inline constexpr int kMaxSceneFrames = 400;

Scene simulationScene(const io::Scenario& scenario, const SimulationResult& result);
/// The plant's motion, the object's reference path.
Scene controlScene(const io::Scenario& scenario, const ControlRun& run);
/// The robots along the task, the object carried by the first robot's grasp; no forces.
Scene loadDistributionScene(const io::Scenario& scenario, const LoadDistributionRun& run);
Scene generalContactScene(const io::GeneralContactScenario& scenario, const GeneralContactRun& run);
/// The chain at lift-off (one frame), its ground forces, friction cones and footprints.
Scene mobileLiftScene(const io::MobileLiftScenario& scenario, const MobileLiftResult& result);

/// The scene of any run, by its kind (one of the above).
Scene sceneOf(const io::ScenarioRun& run);

/// scene.json.
std::string sceneJson(const Scene& scene);

}  // namespace coopdyn::report
